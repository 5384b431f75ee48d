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

rng: 9025705569547664969 2143820713525959863 7094819299788250213 178770585843058513 1133089253560729136 11323239311928192477 18009079712542856268 13369723532467860532 8177656304035652566 1305817021257344125 17842787637668690163 13534154939772279156 7718179581784396437 5280391639830983749 12887020124394151283 16797538878016284141 5360619601776610302 2648012973630922141 9011649233746966220 5846768706579710988 17214063120746747524 12999423426715062013 15854506323962569302 12261697600146201424 14542843794425447357 15540889736229239894 8754518647845390880 2860703683699760630 5154970660065540892 11453128231186071632 16025615812272770155 14760062546047993071 1360976660979119108 3361078584254786660 16827622347790469283 12807121109124982654 15473395735589983897 10771919887517216530 10885394209325903675 2851597595817444779 12437716355334463442 10494689872441309300 703248055601982875 109387382433392358 2804422681228148927 3327976022217407401 3935335610367837569 6294248925496957036 1569338352744107640 13751914846427464598 10412602207345741356 10093786806223287455 7789496111739550161 14849727823134557161 9333655396095330208 11992553490185267627 12823468493091881946 7583013639297594894 9849172816511004500 17492561290093267265 1596678674646090512 10895847798563577512 5260767350528161895 18199646567359683798 14411371112263616866 1607018703610538948 13877666833876902452 8720233998341531077 4349238141104753723 2974400147800980873 10925947726047736765 15218618439800139568 3744727818502662832 14107283473340768790 15054522219416641949 9403117310612667974 14139240798764224976 13522435110646729951 3116069630069105330 15207435487161340268 15146564481922650409 17328395734996545620 4005534286169791040 6504113762197715747 8727562079974405696 12781085722415874653 16818528409254975258 3153998246437959999 18426214986243847646 13017821724406463304 216410375434880661 6098631454660287228 4571769894382664335 13514832963675573213 18223028149388151938 3777757315610357618 14801333865357505622 16248521113139792219 8906687299874644634 16761205467429224696 17511374438081524021 15725131051149531163 12383320650708427902 4626967739468938258 11831813003890952168 13632137747721979836 15905105297862172906 66323403294412739 5674268972450413181 9575706128970027151 9310004986801912824 8703591452228694703 6760967669619645668 14702512635345640919 12560701630593598501 18314825854021398930 12057562302160753345 818914786857544900 14800306188133925582 15371071202878472915 14727899232004643980 17224960839801990635 18344338914521636207 1261103065734058652 16117450606721532335 13408946513181871462 6900629289309024833 17984920692015903730 1175237081938304694 417962011019319122 6107591643880071469 16839368565015354862 6250405675884843157 1131668413822345437 14842316538567790810 2547422523680210681 7453526173027132118 252854953818791231 15833437505073080172 8356789240601300249 7611739036349238575 10388744945281091305 8641304110113002981 9777818046735620399 17987585103040192837 4893704274771831769 4406043750734583317 16307642467330729804 9594009797113661682 10839785222567499356 15343019751214528794 11659677244634462845 11334288815132339848 15586059964965874059 4669488160931549021 11775958013423434321 11429997418352813834 9378185346480104398 14239536993354435989 8067633639622621682 11469881577431347845 11441348680738031098 5395872345220828960 3217121447965459343 10187350700556021306 16827392736753822269 17071627792620593017 16180254062083191539 18217226244049404342 16579789661634809486 7938930536461787473 2839854674787663072 16009306429646083480 13785847786667720819 8372548134727130894 7337994029451952609 9197735451107412082 3740385257193633708 12543018645670846158 1161372459751330968 10080536983985066803 4588643226903785959 9345689395465332962 10220988517305758532 2047380023158044778 13685462801479967377 14741519590530254220 3799525059128777947 8583236063845140315 5165044584196685596 16406098322301018765 9408056819412051290 6919811776423996389 18290210100561706172 14837032060515656353 9110584301535771044 3883374632731111730 1178938190640848277 1639416383670693146 7414225738936544934 2315235554112740020 11989973625419452633 7543878197549679228 9243658344950470940 15583624380592573675 15312006703467897176 2634660526777468062 14540590702551636497 10886447158248360394 6950773244804375507 17654036057640216637 8978647033759778233 6824509896551210274 10388197726122163462 9737417389539284218 1844468890358453544 11208487333678120372 15028339243556161080 14184360920617686655 18012327233654552087 1485565829283790680 16200178366697293751 9338184679424330310 18012004649786402311 10931981542594108307 17953726393739125519 9894937907120004848 9390166177953155136 15080098425039514149 8605660961116699529 9152602969804594246 15393228047603100968 13289211056433889320 14559156871262534728 6679345753423748079 5407749979213426880 14389490656890195105 9925185038524765478 13218912130937608056 8210637106797669409 16786793471921686420 11260885179720783721 13820562681828204057 7938441413666368532 16771863766495253178 17227204359496361712 16938189673440753709 5745301611571315973 4970165566774290885 6567294812008182111 17567461768371841849 9424090891022802033 6178352593951032744 16741665974907580991 17620275593410421453 4251019459445733736 11042576537779864440 13495742677995230012 15012224114494023875 1483281259917678942 8968970021973011265 12462838210977520359 7830249203477463800 10163921745955580125 9850611754881154153 10760418672020654681 8488746080147717651 8837989031969128983 4004778260032079727 15554435354446179146 7408371989727050595 13079070332898333078 4345831402193501064 8274546569879607792 2665679895048426576 11478090748162357420 5134470420819256494 9946483802447011473 4171389542987350157 14530279414922405352 12363298735085889396 12943541472237489532 11838948718667898246 3398947597895725109 12868848022735307468 18330216079554694578 16758583615947290463 8825386665215259194 1241208082672920617 16465219542165460117 1137503479848026297 6801589628664074230 11127379458530479381 17663442793956469638 11254910848850515082 344994678917748206 10999218907497354182 13828883962968339945 1657589142210994125 6821676922032882255 10072105010471202185 11955178796743750911 5364724743314957124 6011695556485685881 7385429296304983656 1950630082397661291 1129983998525155189 16996248156245287395 10410317614886915217 17790581124134284734 7453538649970437281 8932305840253254812 54
next_genome_id: 10000
next_species_id: 135
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [0, 12, 26], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 5, 21], [10, 7, 23], [11, 5, 25], [12, 8, 27]]
  splits: [[0, 7, 10], [0, 8, 12], [1, 5, 11], [2, 5, 9]]
genomes:
  - id: 9900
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5080560171471431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.626810604353449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08341613553993288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09945590636311881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9349599207201837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20737739688851375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.961854785199275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5882220696649011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34467031536660964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8610422043832754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4441158716246107, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.144147910529201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23669955185360636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3160779141360575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2151462204152194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1376286868222501, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.452088649872887, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4386000020324094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7618124697066591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3561798412382262, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5080560171471431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6644995631494557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.043059800822366635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9610543066309476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9349599207201837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3409423685122668, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.231713224122972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5882220696649011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3473230596868158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18799194271837621, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9011547575918561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.144147910529201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1581585592735017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3160779141360575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4292925750337737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5534503826247326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5041069072164472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18902348744283431, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7618124697066591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.702571881163035, enabled: true}
  - id: 9902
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16018673125517752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9968595481280493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04716845434217487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3054611040323677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9349599207201837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8418054694059669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9208410150945048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7866384933516499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2080921579793643, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6140304256701564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7860278620802479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.144147910529201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38687879195586217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3160779141360575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3199110939803771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.954995937714421, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2662443433089481, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.018913379782189543, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7115324669414647, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9517616991056357, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12945997056358438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0818008905428864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08341613553993288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16548953533352484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3684013260462273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8418054694059669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.231713224122972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0647650910703172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.721693755497528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4284553861672169, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2509627379896998, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.461367926656634, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1581585592735017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3160779141360575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6915048740564906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1376286868222501, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5041069072164472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7412852682196716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3372752700423076, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.680424546649542, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3057424898634919, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4669388244515673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08341613553993288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769982892037167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4289557557877957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44788178237868087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5006151393307563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5694300075717317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34194063537588093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5942677422185274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28304649502038576, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.144147910529201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4541120332616192, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3160779141360575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5837728101470743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1508238746586688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5441904553345698, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3212547020781745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9780193657675511, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18150972602043058, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3057424898634919, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.626810604353449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08341613553993288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16548953533352484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4289557557877957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8418054694059669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.231713224122972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5694300075717317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34194063537588093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37960368069942824, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2509627379896998, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.144147910529201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1581585592735017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8471105762910196, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7366838781568692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25856829586400676, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5041069072164472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49667090530677277, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8320209448187355, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.702571881163035, enabled: true}
  - id: 9906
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3057424898634919, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0818008905428864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23986897214534358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5286378282158797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4289557557877957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8418054694059669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5006151393307563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7866384933516499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5775422994069462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6140304256701564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7860278620802479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6322743915431781, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1581585592735017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3160779141360575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7366838781568692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1508238746586688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6043508331248271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2966503163438027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7535519995799573, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6446647129528282, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9928030461568556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.14857785920186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08341613553993288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5286378282158797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6591340673289774, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3409423685122668, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.231713224122972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5882220696649011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5775422994069462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07458486244831197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9200053145061868, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8408096955906983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8162583606281029, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3160779141360575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4475078272608519, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1376286868222501, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6043508331248271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49667090530677277, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.87974851830407, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2063103755496518, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07045992353857108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0818008905428864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08341613553993288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5286378282158797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3684013260462273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5281124815833176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9208410150945048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7957895572705647, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8409011907942148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4284553861672169, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2509627379896998, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.840647025601927, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3352542497542504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7620363054652111, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6915048740564906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1508238746586688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.381512372669282, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3618657177772464, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3372752700423076, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.680424546649542, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7292494988670855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.626810604353449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4601586455379329, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09945590636311881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0322444132261641, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20737739688851375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9799297888757008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5882220696649011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3473230596868158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8610422043832754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9011547575918561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.144147910529201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1581585592735017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3160779141360575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4292925750337737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8891267217342917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7825278344738174, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10943691557920276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7618124697066591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3561798412382262, enabled: true}
  - id: 9910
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46974453010458517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0818008905428864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7769916711411611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5286378282158797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3684013260462273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8418054694059669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9208410150945048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7866384933516499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8409011907942148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4284553861672169, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2509627379896998, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.144147910529201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3352542497542504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6022495787346522, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.712904539954118, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.11001477282024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.381512372669282, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7412852682196716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5463881119687595, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.680424546649542, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5080560171471431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1405947392969873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17182000887169846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09945590636311881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3684013260462273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3105080340515619, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.961854785199275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7957895572705647, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6303453769670607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7140696678886955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.726577456665736, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.840647025601927, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3352542497542504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.930401042907463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.006352914548944877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8105631824138373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.381512372669282, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4386000020324094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3372752700423076, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3561798412382262, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37647804226866294, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4745546877119156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08341613553993288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09945590636311881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5846211832611918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8418054694059669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.961854785199275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5882220696649011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20965448060597258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.555854788916477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4441158716246107, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4317078130268601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1581585592735017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3177025508872857, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2151462204152194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1376286868222501, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6043508331248271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.316476452729898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7618124697066591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3561798412382262, enabled: true}
  - id: 9913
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25880282731892007, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2097103910692697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.035424823487239604, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5286378282158797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4289557557877957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24089728491971452, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5006151393307563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5694300075717317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3621513916480197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.555854788916477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2509627379896998, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6322743915431781, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1581585592735017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.934621447313948, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7366838781568692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1508238746586688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6043508331248271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3212547020781745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9780193657675511, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18150972602043058, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5080560171471431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3671465123054112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40528377004004673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09945590636311881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9349599207201837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48424758977570326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1579584137490215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5882220696649011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34467031536660964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.555854788916477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4441158716246107, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1844917837708704, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1581585592735017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3160779141360575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7366838781568692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1508238746586688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3195430565276943, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3212547020781745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7618124697066591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5753659697114691, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5080560171471431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.626810604353449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8838987051985452, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16548953533352484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9349599207201837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4748281435620474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5006151393307563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24404584185326028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3473230596868158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8610422043832754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0824779303755858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.296499018834951, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3233007983235777, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7020977122060217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2151462204152194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07030546666410607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2770609910945692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05245708895914564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6576105597822854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9517616991056357, enabled: true}
  - id: 9916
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12828187534962399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6221731094246024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43815138392683334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03815113775408943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9349599207201837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3409423685122668, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.231713224122972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5882220696649011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3473230596868158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.098285320451185, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4441158716246107, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.144147910529201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1581585592735017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.407736006773474, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8917339267568052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24501808873366127, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5041069072164472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49667090530677277, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6675349895723821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.702571881163035, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3057424898634919, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.626810604353449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08341613553993288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3752306318183296, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5760064211540246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8418054694059669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5006151393307563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5882220696649011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34467031536660964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8610422043832754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4441158716246107, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.144147910529201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0011334540973418628, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3160779141360575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11474281775790302, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4273808606429381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6043508331248271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3212547020781745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7618124697066591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3561798412382262, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5080560171471431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.522628569998121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04716845434217487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.022446776941533478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3684013260462273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8418054694059669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5006151393307563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7957895572705647, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.171287932442665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4284553861672169, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0824779303755858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.1880940442731474, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1581585592735017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.802544956994879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6915048740564906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32014020111838726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2770609910945692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0006543922570951821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7576319632967212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8186686681243769, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3057424898634919, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0818008905428864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08341613553993288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5286378282158797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4289557557877957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8418054694059669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9208410150945048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7866384933516499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5775422994069462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6140304256701564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007390733113655679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.144147910529201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6515086830735224, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1395516993690036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3199110939803771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9121026232275129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.39644556211799253, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.018913379782189543, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7893184517050427, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23467161031816308, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3057424898634919, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.626810604353449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.002243333800329, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5286378282158797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9349599207201837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6158222741071064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9208410150945048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8770077347034364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2828630412264597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6140304256701564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0824779303755858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.02983262701229572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3178832812156605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3160779141360575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3199110939803771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1508238746586688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2770609910945692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4386000020324094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5463881119687595, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9517616991056357, enabled: true}
  - id: 9921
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12945997056358438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0818008905428864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08341613553993288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5286378282158797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8955335531992785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8418054694059669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5006151393307563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.009480804672165721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34194063537588093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4284553861672169, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2509627379896998, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.840647025601927, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1581585592735017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3160779141360575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6915048740564906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1508238746586688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.29364190580158467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.99029891502654, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3372752700423076, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.680424546649542, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12945997056358438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0818008905428864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08341613553993288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5286378282158797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4289557557877957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8418054694059669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9208410150945048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.02938245478060686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0135643572644868, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4284553861672169, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0021884639200703826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.840647025601927, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47178342959179514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.102928572406473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6915048740564906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1508238746586688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6043508331248271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7412852682196716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2457509325387275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.680424546649542, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915852263412746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0818008905428864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.545827602298123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5286378282158797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4289557557877957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8418054694059669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9208410150945048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7866384933516499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34194063537588093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.555854788916477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7860278620802479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6322743915431781, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1581585592735017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.526423459573195, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2915597512739685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1508238746586688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6043508331248271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.018913379782189543, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5463881119687595, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47257902658183243, enabled: true}
  - id: 9924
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5080560171471431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.626810604353449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04716845434217487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09945590636311881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9349599207201837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6158222741071064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9137381714099101, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6657629893335364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2828630412264597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.555854788916477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0824779303755858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6322743915431781, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1581585592735017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3160779141360575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2151462204152194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32014020111838726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6043508331248271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4386000020324094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9780193657675511, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8928925468282864, enabled: true}
  - id: 9925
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3057424898634919, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0383685647466927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08341613553993288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5286378282158797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4289557557877957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8418054694059669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9208410150945048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5694300075717317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.01166339746097661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.555854788916477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5124190229653679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.144147910529201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4541120332616192, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3160779141360575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.14962931915151245, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1508238746586688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6043508331248271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3212547020781745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8127014706438549, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18150972602043058, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8525231645870384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4166973782049467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5210300255590815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1029364948943043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9437072679998666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.833907223174294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15374084636707008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5791633390494484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0285669915004299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8456469574156027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5281981699774183, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42318353699231204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8933185262687144, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3147742320486838, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23550365576860738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7253431501099563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46057018465084265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7609218467708538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8691022968565463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.29461932692244175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.351910906794319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3895697320457696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23385619865140794, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42448530270171525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.113175468613317, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3544021448236747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.566748714863376, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6551527370823116, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6030377877404007, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23971840490998664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4519384727087716, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47066754739845124, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5942251354551684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07311232504959597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.109471906021059, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9850532470386859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6726600752853562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.0659422497673274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2440954307170191, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18680016319784962, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7235386423114205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2530919315489372, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2785078763146818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5117351263808785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.2452371682464096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8607506221238983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6410736050745727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4455911747363466, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23550365576860738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7253431501099563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5759867684741091, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07644639541515197, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3715175751992438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16213369278684722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.351910906794319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3895697320457696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2752433961147947, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12176420736112431, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.848697095524851, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2785078763146818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.678859158786159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14293174545779896, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8607506221238983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23517288235368178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23971840490998664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.429064650502957, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23550365576860738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6982483957819117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.023556837015184184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.109471906021059, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5136801323520621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21867767561800447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.851358031305314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3240368708260393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7938928813469706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3719142776746043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.831314176294312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2785078763146818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5117351263808785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.2452371682464096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8925870214091731, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6410736050745727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9142522457219582, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23550365576860738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49197529466104717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6193656731974977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08774740074197676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.851358031305314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3240368708260393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3719142776746043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.831314176294312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3251687367505856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5117351263808785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.009701368496306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8925870214091731, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3741790595113836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28263120762479643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03878380766845124, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6859117570530453, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9855899915136548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49197529466104717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4002593549611078, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3316749119596555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.516925053557046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.851358031305314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3240368708260393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10622387521796292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.155723019091881, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1889262782556251, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2785078763146818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5117351263808785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.890297137118427, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8607506221238983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6410736050745727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28263120762479643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5942209999144817, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23550365576860738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5942251354551684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07311232504959597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.584494862897147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0906232131626743, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20897257400734515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.851358031305314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3240368708260393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4697442005931367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7605210509993954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7235386423114205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9863837377367464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2785078763146818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5117351263808785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.2452371682464096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8607506221238983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6410736050745727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2095037978753969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3211272563498594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20978832555693888, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.565690765982941, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25766745369807564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24759162647874797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8357660966938414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.024412460200135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.918705301542909, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15374084636707008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9252999278711103, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9719275250792219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0251836092170228, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.584959174257733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.098161104263595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3741790595113836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8194952826309884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4519384727087716, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23550365576860738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.479240673980396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46057018465084265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6193656731974977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.351910906794319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.52274911543336, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7377199855225407, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06618894551654066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0061429427864406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8970535231874683, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.043944884289945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3054665066775997, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8607506221238983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23517288235368178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08635227810980245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.30176019635986656, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7891031469014951, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9473618888169542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49197529466104717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9343766636550221, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5136801323520621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1915617630587063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.447917434771513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3240368708260393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40883900013489405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3719142776746043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7887804526630173, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6289689458912893, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5117351263808785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.2452371682464096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9902974400442766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6815919759748799, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6886427459884714, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4519384727087716, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23550365576860738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4166973782049467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5050152869456666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.042184405038616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1378560814076644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.016883366393926624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.447917434771513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3895697320457696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15374084636707008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.831314176294312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5693960525125057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2283182892201692, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.584959174257733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6489937257439498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6815919759748799, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7921712788157055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2555432748973178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8555922566777322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7334411233520148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6475130323885654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8357660966938414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.222618875088665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3213283006298434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.831314176294312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14886232973704022, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4439317380975347, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.582603225232241, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5281981699774183, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5059916969616058, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8933185262687144, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3147742320486838, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23550365576860738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5942251354551684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07311232504959597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.109471906021059, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8615487528088202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20897257400734515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6632610410242283, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.851358031305314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5083855007544273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1646075025148308, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4609440390220845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.032843659412719, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.612027680459061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2785078763146818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.948650919710341, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.777861916329115, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8607506221238983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23800597366036935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1991173116041916, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6842418228174996, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23550365576860738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07311232504959597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.584494862897147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5992768750169435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35305518456106566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.851358031305314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3240368708260393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1646075025148308, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.35361720325351104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7700946421948993, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.612027680459061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.185319955154229, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5171760029134835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.2452371682464096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8607506221238983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.148524352964034, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1991173116041916, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38331663520699105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07311232504959597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.320250929054622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20897257400734515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9904329610351357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.0659422497673274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5312037129842146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31920985451292705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2044057354413513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2785078763146818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.5052973832138354, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8607506221238983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3741790595113836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08635227810980245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7891031469014951, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4760595652806554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07311232504959597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08220373881230092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.447917434771513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3162708209041596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15374084636707008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7373850345310586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.612027680459061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0251836092170228, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39798740972309365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.2452371682464096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9902974400442766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39647038553706043, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23971840490998664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7891031469014951, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3784363491601823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6566947954667023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.550716955996024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25766745369807564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9288251056357255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.447917434771513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.024412460200135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4423412686846153, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7887804526630173, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0251836092170228, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.584959174257733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9902974400442766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15184810702351115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23971840490998664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5983495020812473, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7424855288996267, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4604968156779905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.050076885311083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4705102945648827, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6746464649479345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5550214082608753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8357660966938414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.388758257187274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4824443109961836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.831314176294312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4439317380975347, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.599695970400614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8607506221238983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3741790595113836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.36557128948808615, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4519384727087716, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33314243698673024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6566947954667023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6193656731974977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0356213919002817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.635859100794862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.825357236084839, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4766177994599321, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15374084636707008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2044057354413513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4749657894291262, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7688963770483043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.584959174257733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9902974400442766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6815919759748799, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23971840490998664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6235806983859671, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23550365576860738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07311232504959597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.073245521802828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30429067165558044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6612954025670557, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3240368708260393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1646075025148308, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18680016319784962, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.831314176294312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.612027680459061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2785078763146818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39798740972309365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.8041609394013984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8607506221238983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6410736050745727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1991173116041916, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46542445616425465, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3090441879878605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1976574784901661, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4166973782049467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.132546002242186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0180247357821073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3715175751992438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.447917434771513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3895697320457696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5593824430212988, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15374084636707008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.831314176294312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2785078763146818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5117351263808785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.584959174257733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7300414835141424, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2973409368946853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1991173116041916, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23550365576860738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46057018465084265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3178108249247558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.854204136445851, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36194281444152043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.351910906794319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.275981555498764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4350078164861581, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06618894551654066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2044057354413513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3456328364182781, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6372126778233603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3273879139658167, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8607506221238983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3741790595113836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08635227810980245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.30176019635986656, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3090441879878605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7548702684022168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5050152869456666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.042184405038616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.387851528926098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.447917434771513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3895697320457696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1607229045432152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.831314176294312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4544665932737238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2785078763146818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7671029999051591, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9224898309332468, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6815919759748799, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23971840490998664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.470259467365806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5680041661386581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49197529466104717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.109471906021059, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8623629714392083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5136801323520621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2604866507821376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.851358031305314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3240368708260393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.445527114308369, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0547583455543984, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.45020756746458357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8040675677272064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2785078763146818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4305794315653515, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.2452371682464096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48030275001718103, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6410736050745727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5370845150848054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7891031469014951, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3584279255178562, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4166973782049467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6460440377451566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.042184405038616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.387851528926098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9288251056357255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.447917434771513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9510964089839304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15374084636707008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7887804526630173, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3805400305214091, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2283182892201692, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7765148723623005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.584959174257733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.191384193624133, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9005257063699927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23971840490998664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1741389623862219, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9565271078448425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14025093857185345, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5464145740749284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42950602693719264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.480395883637424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9437072679998666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.338016294169768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21357615126242258, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7272281012239592, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5791633390494484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6652763628769998, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2308763370484301, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8456469574156027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5281981699774183, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2088906257418468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7216508196226423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3147742320486838, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8200196878026067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7253431501099563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4166973782049467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3385722340817027, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.7359114121285706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3895697320457696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23385619865140794, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12176420736112431, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.217058277336799, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.195634784267323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4419278850155246, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.584959174257733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8607506221238983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3516505410159537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23971840490998664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3689579034663877, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7794826840150788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5580062957083756, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46057018465084265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8691022968565463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6193656731974977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.447917434771513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.52274911543336, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06618894551654066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.831314176294312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2283182892201692, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.661645605444552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8607506221238983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6815919759748799, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08635227810980245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05576700497166276, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9156227885978129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9855899915136548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7990666046915659, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3316749119596555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6536673648824256, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.60323541449066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.040268014714042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3190372497784084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10622387521796292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.155723019091881, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40676685765847725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8376782495679702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5117351263808785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.584959174257733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8607506221238983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9507771723784795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23971840490998664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5942209999144817, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2555432748973178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4681914521650883, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9444279873573809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.109471906021059, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8691022968565463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6475130323885654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.6621655031290645, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.222618875088665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4867028969541964, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15717846075690556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.201674281155231, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4439317380975347, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1874782665555459, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.783550810169434, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5306598375523212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8809213365950495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28263120762479643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23550365576860738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4166973782049467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3385722340817027, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1029364948943043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9437072679998666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3895697320457696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23385619865140794, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15374084636707008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5791633390494484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.35462894630925657, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3544021448236747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.584959174257733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5281981699774183, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.007785754462426214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8933185262687144, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3147742320486838, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8525231645870384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6943870206221279, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2697547715405537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1302947618695736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5879268760474661, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9437072679998666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.833907223174294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15374084636707008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4918880800890153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5669642920303968, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5216852869116289, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8456469574156027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4873792869748437, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2088906257418468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9342899571400003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3147742320486838, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23550365576860738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6374798248337389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.109471906021059, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1828132560710523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0781958891900216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21867767561800447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.851358031305314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3240368708260393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21552247452451168, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.831314176294312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2785078763146818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.28418120099295074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.2452371682464096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8925870214091731, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6410736050745727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28263120762479643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.715679662418558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5942251354551684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.006597425158438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3978648428297364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.962899159613908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20897257400734515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18973544829018285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6726600752853562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.0659422497673274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18680016319784962, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.87873109206515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2785078763146818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5117351263808785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0871915516628095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1742818752092996, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6410736050745727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1991173116041916, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5731836143914631, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4166973782049467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9821680008796891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.013963455888455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3715175751992438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9437072679998666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.338016294169768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21429780207750154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5791633390494484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46009453963562563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8838583938019882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.31717605890527506, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.648319287507109, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8293233184993621, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.430720869249017, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9342899571400003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8781177525170956, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.833739979002599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2644839706167808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46057018465084265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8691022968565463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5769238234199477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5085540864759939, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.267610085443923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.52274911543336, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06618894551654066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2044057354413513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3251687367505856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.661645605444552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3077720962846313, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3741790595113836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08635227810980245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.30176019635986656, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09421270650216729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5573847129333412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3791169146054945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7352395101114323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4988204039105413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7851278463835671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7760189378288029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26864522898915055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6329287577617965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40841122420544484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8323129625964565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2745230372558036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5058360984319059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4460956222674524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9397693589498519, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.679340351135051, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7692743897648331, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09421270650216729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5898088143101559, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7092064434424972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1423810396073066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4988204039105413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7851278463835671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7760189378288029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26864522898915055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6329287577617965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8150490026281589, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8323129625964565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2745230372558036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5058360984319059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4460956222674524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5141909899394888, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.679340351135051, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.456112947554224, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6658008452119968, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5573847129333412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3791169146054945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2776699847879707, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4988204039105413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4241530725933966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9536052133519459, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4512096517635498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7482478615269585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40841122420544484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9952830171230784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2544338059746133, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8585046098846509, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5058360984319059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4859667765813653, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9397693589498519, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 12, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09421270650216729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5573847129333412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.603726817648857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7352395101114323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.649348259969861, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7851278463835671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7760189378288029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26864522898915055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6329287577617965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5576942462374698, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8323129625964565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2745230372558036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.997633040040664, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47479129444759005, enabled: false}
      - {innovation: 16, source: 1, target: 8, weight: 3.4460956222674524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9397693589498519, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7035187927235448, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7692743897648331, enabled: true}
      - {innovation: 26, source: 0, target: 12, weight: 1, enabled: true}
      - {innovation: 27, source: 12, target: 8, weight: 0.47479129444759005, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0023716090552197144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5573847129333412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5056115552168416, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7352395101114323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4988204039105413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.625091861502712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7851278463835671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.944670531435412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4512096517635498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6329287577617965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40841122420544484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8323129625964565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2745230372558036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6136316350103765, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5058360984319059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7317912969550555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9397693589498519, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.679340351135051, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5638732579287371, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6658008452119968, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5573847129333412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.529346254304299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.66480269496369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4988204039105413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7822117424528254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9536052133519459, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26864522898915055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24290384554930367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0318473014116911, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8323129625964565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2544338059746133, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.312870769989692, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13774993932761526, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3570956797821676, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6515297045964012, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.52122065665181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5573847129333412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3791169146054945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7352395101114323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3457279523885128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6429687116929714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6065480123488405, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3062276845303118, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26864522898915055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3024166131174593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3132577100659142, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8323129625964565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.14614442711193198, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5058360984319059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9397693589498519, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7198502773110151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6658008452119968, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5540856610879735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.118584771389743, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5754357078358779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3457279523885128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.732792854208028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7822117424528254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9536052133519459, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1523135119226375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3024166131174593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6665602127769941, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.19907036867485, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2544338059746133, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5058360984319059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.174181331994049, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9397693589498519, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09421270650216729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9744249456727254, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4913943532359795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05395776675136055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4988204039105413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7851278463835671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1228031815973265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26864522898915055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6329287577617965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.962906018485969, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8323129625964565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2745230372558036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3092656019620496, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4460956222674524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2087212226788273, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.679340351135051, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7692743897648331, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09421270650216729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.33693977175885736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3791169146054945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.714391356686145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.319797298421372, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12443409837496433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7760189378288029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26864522898915055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6329287577617965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26439775480674144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8323129625964565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09090786419530317, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3412043350676963, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5058360984319059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4460956222674524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9397693589498519, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.679340351135051, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7692743897648331, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09421270650216729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5573847129333412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3791169146054945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7352395101114323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8484345749556425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8120741850451363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7760189378288029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26864522898915055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6329287577617965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40841122420544484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1847795121717104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2745230372558036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7715200230133604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5058360984319059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4460956222674524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9397693589498519, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.679340351135051, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7692743897648331, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6658008452119968, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.006482049461017159, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3791169146054945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5754357078358779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3457279523885128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0675607977450374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7822117424528254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9536052133519459, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4512096517635498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3435695908385044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04648211820873693, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5541093343575696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5058360984319059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.82672763410905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9397693589498519, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6658008452119968, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5573847129333412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0381230626843192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2078916899262384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3457279523885128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0675607977450374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7822117424528254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9536052133519459, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.686590713992345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3024166131174593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.209413059203027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8281163095357025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2544338059746133, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0057988060361762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9866270900971736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1445138656993123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5573847129333412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3791169146054945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7352395101114323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.043101612706608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7851278463835671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7679130826589616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26864522898915055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6329287577617965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8136849080922666, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6930841477714468, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2809217115726779, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6008835480934132, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4460956222674524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39319183856736717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.679340351135051, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7692743897648331, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09421270650216729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3215636618543445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3791169146054945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31401091199057535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4432447101538723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2854164559244494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7760189378288029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26864522898915055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6329287577617965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40841122420544484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8323129625964565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2745230372558036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2390399690839475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4460956222674524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2952128139732564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.679340351135051, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7692743897648331, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6658008452119968, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5573847129333412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3791169146054945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.370291665076504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4988204039105413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4471109862149729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7851278463835671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9536052133519459, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.12042302218222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6406139111124747, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8044741427148496, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8323129625964565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2745230372558036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5058360984319059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4460956222674524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8341305965164548, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05122729486608435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.477400377587518, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35960457942713786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5573847129333412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6083805635977464, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7352395101114323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4988204039105413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7851278463835671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9536052133519459, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26864522898915055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3024166131174593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4335802976821994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8323129625964565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2745230372558036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5058360984319059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4460956222674524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2948976498658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0262772507962032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9684167805477841, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09421270650216729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5573847129333412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3791169146054945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5754357078358779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24122445960415662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0318548939168326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7851278463835671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9536052133519459, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4512096517635498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10829963541321797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6665602127769941, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2745230372558036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5058360984319059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3174458535357174, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5860699602535058, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3065194401132203, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09421270650216729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9582669894940627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3791169146054945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7352395101114323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4573588453346242, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0551337153651237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7851278463835671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22052508513856617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26864522898915055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6329287577617965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40841122420544484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8323129625964565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2745230372558036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5058360984319059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4460956222674524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9397693589498519, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.679340351135051, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7692743897648331, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09421270650216729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5573847129333412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3791169146054945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4800055379440433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4988204039105413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9318110237475967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7760189378288029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26864522898915055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6329287577617965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40841122420544484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8323129625964565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2745230372558036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4292401035201532, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5058360984319059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03375209740697205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9397693589498519, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.679340351135051, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3635400191672812, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.333785913025159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5573847129333412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3791169146054945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5754357078358779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4988204039105413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3440773653215756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7851278463835671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7760189378288029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26526717759279583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1483979116420964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6665602127769941, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8323129625964565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2745230372558036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2223099382690692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.736087296352571, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.30952700959831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9397693589498519, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3381318678599556, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7249360483014584, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3457279523885128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253167263679297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17193340382796518, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8276353616853735, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.077448679441037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7491289555861356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7431131643997504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45240917471526676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17193340382796518, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8276353616853735, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.024875319152360742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7336231586859612, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.640788273040827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3860598657010401, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5754357078358779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8672422571600722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1075850051564284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9351308343557809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.101508311277244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0780764758767889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.043108748409216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3562260349484601, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4192247551901138, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3457279523885128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253167263679297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18359434248565532, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4905488671454503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6864480264692754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.015248365307803, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0998956949118464, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8524157884533917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.640788273040827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7285803267984058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9989262340314462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8672422571600722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.997341807422261, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6208067354993354, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.745098400406009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.101508311277244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0780764758767889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7524333383057988, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22840251528471223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.043108748409216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.086384008268312, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.166165726656031, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7285803267984058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5395791035640825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5754357078358779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23368613442679187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1075850051564284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0036929505418186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.745098400406009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9919099262748647, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0780764758767889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11444671045453436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0076207802705754, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5754357078358779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5502032303492259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17193340382796518, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8276353616853735, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.537218045556801, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.35290668076108433, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.043108748409216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.237786144344977, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7368028251694896, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.260262682488406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.06271669323907902, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.640788273040827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4907087710464342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5539690333653822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1025662246533923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8672422571600722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1713802921214396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1075850051564284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17193340382796518, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33333808951586497, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.043108748409216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.814216645532491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.640788273040827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7285803267984058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5754357078358779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8672422571600722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1075850051564284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.745098400406009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.101508311277244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07173625279298734, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.043108748409216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3366578956162143, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.640788273040827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7285803267984058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5754357078358779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8672422571600722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1075850051564284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4867577308081645, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.745098400406009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1759779481375316, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0780764758767889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4115548384208343, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3057962388258494, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.043108748409216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.920930834199687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.640788273040827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7285803267984058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.65043559315337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9734763676253868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8672422571600722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5355742787031224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.745098400406009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.101508311277244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0780764758767889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6889394168654179, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0496442845211806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7476559131630902, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4154869047390735, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3516069144600351, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 9996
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.640788273040827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4391944819998312, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5754357078358779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1610235407926377, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1075850051564284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9796097481619983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.745098400406009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7782345155451322, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0780764758767889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7484072983165797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32836972163029354, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2236509213399474, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37671921144792525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7285803267984058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5754357078358779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.32592389165955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8712738243360296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17193340382796518, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8276353616853735, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3930948984103915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.640788273040827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0527376929574461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7348742676252258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5004981547412007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8672422571600722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1075850051564284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.745098400406009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5545733502117254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0780764758767889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0613899303387693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.724451410894684, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.640788273040827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7285803267984058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7217228623444198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8672422571600722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1075850051564284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7273420442688239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.101508311277244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0780764758767889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3407517977970993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2713696779456223, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.981335611845927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
species:
  - id: 20
    best_fitness: 10
    last_improved: 42
    created: 18
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9909, 9910, 9911, 9912, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9924, 9925]
    representative:
      id: 9813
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
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.607494760552654, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2737796306196323, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.23523385699518665, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.03699221103364808, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9349599207201837, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.20737739688851375, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.22207838849982342, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6455918524137644, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.34467031536660964, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8610422043832754, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5076837270503032, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.144147910529201, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8894648344649322, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.3160779141360575, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2151462204152194, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.30576897694881366, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.452088649872887, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8698386927658595, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.16340211503893165, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9517616991056357, enabled: true}
  - id: 109
    best_fitness: 10
    last_improved: 91
    created: 85
    members: [9926, 9927, 9928, 9929, 9930, 9931, 9934, 9935, 9936, 9937, 9938, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9951, 9952, 9953, 9954, 9955, 9957, 9958, 9959, 9960, 9961, 9962]
    representative:
      id: 9860
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7891031469014951, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.3784363491601823, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6566947954667023, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.25766745369807564, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9288251056357255, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.447917434771513, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.024412460200135, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.15374084636707008, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.7887804526630173, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0251836092170228, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.584959174257733, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9902974400442766, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6815919759748799, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.23971840490998664, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4519384727087716, enabled: true}
  - id: 119
    best_fitness: 7.467831227622894
    last_improved: 97
    created: 92
    members: [9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9985, 9986, 9988, 9989, 9990, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9878
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3859744146144191, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5754357078358779, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.008789757725821, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8895416329115181, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7760189378288029, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.219533107686993, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.3024166131174593, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.10154503242425716, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.109628142588967, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6946329447728194, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.6403055089963687, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.031253568649613706, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3895925641732737, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.679340351135051, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7308999103295757, enabled: true}
  - id: 128
    best_fitness: 7.467831227622894
    last_improved: 98
    created: 97
    members: [9984, 9987, 9991]
    representative:
      id: 9876
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3855262506885291, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5573847129333412, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8778317381757204, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7352395101114323, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.3457279523885128, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.253167263679297, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.7851278463835671, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7760189378288029, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.219533107686993, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.5897214907587323, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.8276353616853735, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.15725761778906167, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.38888587806452846, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5058360984319059, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9397693589498519, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7308999103295757, enabled: true}
  - id: 130
    best_fitness: 4.5375218334604615
    last_improved: 98
    created: 98
    members: [9992]
    representative:
      id: 9885
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6658008452119968, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0965857119370777, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5754357078358779, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4585401717588256, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.1647668313077886, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1075850051564284, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5363129028380407, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.6601000489233915, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7415854434584634, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.23786081853373994, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.043108748409216, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7580329446387729, enabled: true}
  - id: 131
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9908, 9913]
    representative:
      id: 9908
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.07045992353857108, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.0818008905428864, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.08341613553993288, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5286378282158797, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.3684013260462273, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.5281124815833176, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.9208410150945048, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7957895572705647, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8409011907942148, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.4284553861672169, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.2509627379896998, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.840647025601927, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3352542497542504, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7620363054652111, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6915048740564906, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.1508238746586688, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.381512372669282, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3618657177772464, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3372752700423076, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.680424546649542, enabled: true}
  - id: 132
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9923]
    representative:
      id: 9923
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5915852263412746, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.0818008905428864, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.545827602298123, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5286378282158797, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4289557557877957, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8418054694059669, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.9208410150945048, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7866384933516499, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.34194063537588093, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.555854788916477, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7860278620802479, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6322743915431781, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.1581585592735017, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.526423459573195, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.2915597512739685, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.1508238746586688, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6043508331248271, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.018913379782189543, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.5463881119687595, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.47257902658183243, enabled: true}
  - id: 133
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9932, 9933, 9939, 9950]
    representative:
      id: 9932
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6859117570530453, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.9855899915136548, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.49197529466104717, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.4002593549611078, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3316749119596555, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.516925053557046, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.851358031305314, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.3240368708260393, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.10622387521796292, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.155723019091881, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.1889262782556251, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.2785078763146818, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5117351263808785, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.890297137118427, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8607506221238983, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6410736050745727, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.28263120762479643, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5942209999144817, enabled: true}
  - id: 134
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9956]
    representative:
      id: 9956
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2555432748973178, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.4681914521650883, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9444279873573809, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.109471906021059, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.8691022968565463, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6475130323885654, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 4.6621655031290645, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.222618875088665, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.4867028969541964, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.15717846075690556, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.201674281155231, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4439317380975347, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.1874782665555459, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.783550810169434, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5306598375523212, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.8809213365950495, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.28263120762479643, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
champion:
  fitness: 10
  generation: 5
  genome:
    id: 557
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48169531903880963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6891721291392126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.055712923065317055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12717990203122143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7179244813919697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6009565807826875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8319971397561714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0651883594664695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8576748131219116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6732902238534808, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7263204367264248, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7599995260328365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4328195970515485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0708937361318174, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6541030808261912, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2213753359230095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.958351054178354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2547478777886807, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14469028301172948, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9426000355565706, enabled: true}
history:
  - [0, 2.3625839906777473, 0.051621897203525835, 0.26947177304518516, 0, 47, 3, 6, 20, 0]
  - [1, 3.325432490534448, 0.07214045980915502, 0.4160097091508901, 0, 194, 6, 6, 20, 0]
  - [2, 3.325432490534448, 0.06512863285767773, 0.38140396014998906, 0, 200, 7, 6, 20, 0]
  - [3, 7.074096934621999, 0.2583506832682502, 0.8840912714680124, 0, 352, 9, 6, 20, 0]
  - [4, 7.074096934621999, 0.4413359836342626, 1.0909412945268377, 0, 432, 7, 6, 20, 0]
  - [5, 10, 0.36224948240757293, 1.4241304966948887, 0, 557, 4, 6, 20, 0]
  - [6, 10, 0.40354355336854475, 1.5120642349709412, 0, 600, 4, 6, 20, 0]
  - [7, 10, 0.49617019555944814, 1.8294768231928866, 0, 700, 4, 6, 20, 0]
  - [8, 10, 0.44602919860347384, 1.5220017044308638, 0, 800, 5, 6, 20, 0]
  - [9, 10, 0.34666877917523287, 1.428715957032615, 0, 900, 3, 6, 20.01, 0.01]
  - [10, 10, 0.47349989584745733, 1.5043498165974714, 0, 1000, 4, 6, 20, 0]
  - [11, 10, 0.5644493683800885, 1.554979202255413, 0, 1100, 3, 6, 20, 0]
  - [12, 10, 0.5727423229501845, 1.622998313886448, 0, 1200, 4, 6, 20, 0]
  - [13, 10, 0.5955664243988859, 1.9479407207142585, 0, 1300, 3, 6, 20, 0]
  - [14, 10, 0.44238047568352684, 1.5439350409824768, 0, 1400, 6, 6, 20, 0]
  - [15, 10, 1.1189331486284366, 2.0039291433799034, 0, 1500, 6, 6, 20, 0]
  - [16, 10, 1.0522866941915086, 2.1682957909235054, 0, 1600, 5, 6, 20, 0]
  - [17, 10, 1.1370105298244102, 2.2977347196133864, 0, 1700, 4, 6, 20, 0]
  - [18, 10, 0.7980162035607415, 2.0344737647876037, 0, 1800, 7, 6, 20, 0]
  - [19, 10, 1.0265782167540665, 2.315282790062241, 0, 1900, 7, 6, 20, 0]
  - [20, 10, 1.1609381280189712, 2.385888916447815, 0, 2000, 6, 6, 20, 0]
  - [21, 10, 0.924990633624235, 2.103407005089737, 0, 2100, 6, 6, 20, 0]
  - [22, 10, 0.7696436769605604, 1.897017154065672, 0, 2200, 6, 6, 20, 0]
  - [23, 10, 1.5506490206115422, 2.865606127037903, 0, 2300, 9, 6, 20, 0]
  - [24, 10, 1.0950784718584599, 2.384972974078973, 0, 2475, 6, 6, 20, 0]
  - [25, 10, 1.4520602870792083, 2.591579063630231, 0, 2547, 6, 6, 20, 0]
  - [26, 10, 1.1516357471945904, 2.4665217251370137, 0, 2649, 5, 6, 20, 0]
  - [27, 10, 1.15605615227424, 2.5114954299757084, 0, 2743, 4, 6, 20, 0]
  - [28, 10, 1.1675370651538928, 2.5282710594112556, 0, 2866, 5, 6, 20, 0]
  - [29, 10, 1.2516315825907842, 2.492197125631204, 0, 2923, 5, 6, 20, 0]
  - [30, 10, 1.066870499453585, 2.2279634544072966, 0, 3063, 5, 6, 20, 0]
  - [31, 10, 1.5018757901128177, 2.7741689497145026, 0, 3150, 6, 6, 20, 0]
  - [32, 10, 1.3657578846650344, 2.6266850733561142, 0, 3258, 4, 6, 20, 0]
  - [33, 10, 1.1923606766431378, 2.610710374084063, 0, 3351, 4, 6, 20, 0]
  - [34, 10, 1.2851695779523729, 2.5683877665218473, 0, 3452, 5, 6, 20, 0]
  - [35, 10, 1.0076265361046826, 2.1932516131197097, 0, 3539, 4, 6, 20, 0]
  - [36, 10, 1.1555633135337622, 2.4237955848185537, 0, 3630, 3, 6, 20, 0]
  - [37, 10, 0.9922310029265242, 2.0187568591747342, 0, 3746, 7, 6, 20, 0]
  - [38, 10, 1.305193107568907, 2.507874728514153, 0, 3821, 5, 6, 20, 0]
  - [39, 10, 1.1710069691097886, 2.405432657731552, 0, 3914, 9, 6, 20, 0]
  - [40, 10, 1.1662484612071298, 2.405014750074224, 0, 4032, 9, 6, 20, 0]
  - [41, 10, 1.3122673749641514, 2.501370374082351, 0, 4101, 8, 6, 20, 0]
  - [42, 10, 1.1939447637941774, 2.5529622831599976, 0, 4219, 8, 6, 20, 0]
  - [43, 10, 0.7782058085273194, 1.8265337800477073, 0, 4300, 5, 6, 20, 0]
  - [44, 10, 1.0298233834682522, 2.4504662080866, 0, 4400, 4, 6, 20, 0]
  - [45, 10, 1.005930331926595, 2.4360391410090516, 0, 4500, 5, 6, 20, 0]
  - [46, 10, 1.2454400303629418, 2.402901797887686, 0, 4600, 7, 6, 20, 0]
  - [47, 10, 1.3442711149143087, 2.7068037782485774, 0, 4700, 8, 6, 20, 0]
  - [48, 10, 1.844886230320002, 2.8376468130370953, 0, 4800, 8, 6, 20, 0]
  - [49, 10, 1.732247080350844, 2.9741230136161954, 0, 4900, 8, 6, 20, 0]
  - [50, 10, 1.33267528336996, 2.7244519569595673, 0, 5000, 6, 6, 20, 0]
  - [51, 10, 1.4902368033219877, 2.8068062479981575, 0, 5100, 6, 6, 20, 0]
  - [52, 10, 1.991964400575344, 2.820859799074655, 0, 5200, 6, 6, 20, 0]
  - [53, 10, 1.9873915389258228, 3.0653375747882805, 0, 5300, 7, 6, 20, 0]
  - [54, 10, 1.678877616346129, 2.7725052084858506, 0, 5400, 6, 6, 20, 0]
  - [55, 10, 1.7577386048494419, 2.969304038627359, 0, 5500, 7, 6, 20, 0]
  - [56, 10, 1.5940857094255032, 2.932928806814522, 0, 5600, 7, 6, 20, 0]
  - [57, 10, 1.585537890000612, 2.7670338432547124, 0, 5700, 9, 6, 20, 0]
  - [58, 10, 1.2375228079498555, 2.4786032270719516, 0, 5800, 10, 6, 20, 0]
  - [59, 10, 1.5043639619976659, 2.631341696115004, 0, 5900, 7, 6, 20.01, 0.01]
  - [60, 10, 1.2457372577613637, 2.598396229603707, 0, 6000, 9, 6, 20, 0]
  - [61, 10, 1.2902394895355553, 2.583487115262544, 0, 6100, 7, 6, 20.01, 0.01]
  - [62, 10, 1.3488416668714265, 2.6683484039993015, 0, 6200, 7, 6, 20, 0]
  - [63, 10, 1.4274644906328036, 2.582430290746652, 0, 6300, 5, 6, 20, 0]
  - [64, 10, 1.6865351890914853, 2.936986899153908, 0, 6400, 6, 6, 20, 0]
  - [65, 10, 2.227726308136701, 3.232611108610911, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 1.704262149252766, 2.9894844649961616, 0, 6600, 9, 6, 20, 0]
  - [67, 10, 1.4219675506339344, 2.48426613757588, 0, 6700, 4, 6, 20, 0]
  - [68, 10, 1.8471285738805039, 3.0149992289402476, 0, 6800, 5, 6, 20, 0]
  - [69, 10, 1.6425181434499256, 2.867813518352903, 0, 6900, 3, 6, 20, 0]
  - [70, 10, 1.2390376266002514, 2.6984239501230576, 0, 7000, 6, 6, 20, 0]
  - [71, 10, 1.5470351199683485, 2.7803197652139704, 0, 7100, 7, 6, 20, 0]
  - [72, 10, 1.6677907631390452, 2.842322613629003, 0, 7200, 6, 6, 20, 0]
  - [73, 10, 2.000558620661758, 3.052726504566299, 0, 7300, 7, 6, 20, 0]
  - [74, 10, 1.88300756742606, 3.2361754692246665, 0, 7400, 7, 6, 20, 0]
  - [75, 10, 2.044735837459998, 3.260011239088055, 0, 7500, 5, 6, 20, 0]
  - [76, 10, 2.0452681914852198, 3.1806750219534563, 0, 7600, 5, 6, 20, 0]
  - [77, 10, 1.99256327780854, 3.133896310779654, 0, 7700, 6, 6, 20, 0]
  - [78, 10, 1.5026838807856462, 2.8099700014157136, 0, 7800, 9, 6, 20, 0]
  - [79, 10, 1.515802186632977, 2.9553274510253402, 0, 7900, 7, 6, 20, 0]
  - [80, 10, 1.6465352541900007, 2.985548947034324, 0, 8000, 7, 6, 20.01, 0.01]
  - [81, 10, 1.6119568725871642, 3.057466736773648, 0, 8100, 9, 6, 20, 0]
  - [82, 10, 1.9961653972482418, 3.2092657414339607, 0, 8200, 6, 6, 20, 0]
  - [83, 10, 1.6622644990595499, 2.996232107682944, 0, 8300, 5, 6, 20, 0]
  - [84, 10, 2.122170936746695, 3.3770753025265328, 0, 8400, 6, 6, 20, 0]
  - [85, 10, 1.9490535353395038, 3.1049051223527036, 0, 8500, 7, 6, 20, 0]
  - [86, 10, 1.4279362604317642, 3.0146034081977087, 0, 8600, 6, 6, 20, 0]
  - [87, 10, 1.4419097028765941, 2.8628796569876167, 0, 8700, 8, 6, 20, 0]
  - [88, 10, 1.7090699020443016, 3.193679633836447, 0, 8800, 10, 6, 20, 0]
  - [89, 10, 0.8468150682263665, 2.29225783572341, 0, 8900, 6, 6, 20, 0]
  - [90, 10, 1.2504251983878987, 2.7099817490305265, 0, 9000, 5, 6, 20, 0]
  - [91, 10, 1.4041123038512415, 2.7907094647135233, 0, 9100, 5, 6, 20, 0]
  - [92, 10, 1.4845619867058115, 2.754632832117244, 0, 9200, 6, 6, 20, 0]
  - [93, 10, 1.1307016400563912, 2.294560092103456, 0, 9300, 8, 6, 20, 0]
  - [94, 10, 1.599651494669353, 2.8153984282174234, 0, 9400, 6, 6, 20, 0]
  - [95, 10, 1.3115171164411672, 2.4810264709933665, 0, 9500, 9, 6, 20, 0]
  - [96, 10, 2.6479012794522596, 3.326946705216868, 0, 9600, 4, 6, 20, 0]
  - [97, 10, 1.5017130785481396, 2.886972161724824, 0, 9700, 7, 6, 20, 0]
  - [98, 10, 2.0101266739188905, 3.1274742880821327, 0, 9800, 5, 6, 20, 0]
# checksum fnv1a64 89ded7448e1c1402
