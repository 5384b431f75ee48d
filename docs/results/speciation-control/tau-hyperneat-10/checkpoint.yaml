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

rng: 4457253396592771968 18051080110616558230 2780193120671005914 3112520913441869048 7428927859921078551 14824905953407122825 3870213677752305306 7624349923606011480 3551401725230986678 1653069966841230201 5558436108004949355 1012309793506148311 12232549091713988031 16732015250319564210 6613838878776709298 6456760161276890113 7066918421248292689 12603661258452282203 2773800624090693149 10801239412795358187 17224367802220351249 9858255909262437973 15683566515152280515 8949171556366949659 675729340564755518 4173268503245435402 13905176362720298851 3035862775204940519 10058613788195191182 12420626836895157506 8354383617914239844 12737767408253165460 9616852651470780198 1395330204356515269 9114739270533713651 7260309442350496673 13647491569958160851 13576492331198216586 15766807884957204112 10620735083321147441 3409634202461130423 2087269511507013902 16534866432345037113 166229699303036792 6471208599835661683 10025939555159312695 334492027350943579 6789607836839581527 11365613641723408675 4455314048075005463 6885640291072157050 14675143116590257389 6654958831988205081 8715706468663102373 94045486601006934 1427630333937137516 11626662688711968957 2533992209174061085 15719644517614242287 3519520533957628748 7926965448770146644 12996164465634812745 15244016078787992880 17371676552873820864 8979650649338127665 5206246973444435939 17294924884918644681 4127891922628586748 6193579583569991885 15319805476163484106 742989775516737801 935075397400675102 2236836911104586893 16804101953436223313 14699543482100385889 15459345763455693381 6529531422323677017 15985115987865311514 16140683209213110046 9706645321410676406 18147809123986056763 13764493155918077865 14855431429361533827 8076139638976757142 7650202396665404654 3640437686199814293 1935483709222089396 13391461187836956727 4686354596367059068 16116933364482427510 2039510148506401636 2237066553500319682 17162241137918876637 5886165614569058365 8949345735549960032 3357194347759015325 3737795782300815219 16370985984179212797 16005420881722036340 5196663832821882409 9421154382509010845 1873844838770753660 9947361293056954700 990593432474019363 9067913664239959919 2421499273190932358 6971850594246382104 626724195375083862 10555198358179576214 16419792566053468668 8485252919925399284 4446105902767261999 10069597572586055453 5503295814368747053 11730043618218905584 14954157191613301155 14148998383941646425 15493963679782309596 17387326939169030243 13334277755733868421 13622908151937432309 13596955336313626012 16490866895367582973 17994503730031098396 92362396110552291 9326415179814079744 12577317781004343934 9922774117469138339 988330534037408937 1826139718354322809 9515935128127718947 12624534331923825715 2429383130188312390 16826842084806075478 1453511736902971918 7016522489763287313 8755980215355688772 15299615934337923087 4433087814786916407 18159132236117357532 2167241341248844797 16007359363859849481 11032534523649406617 10494420676334012934 11069539134210619146 10328298033067081940 7912732904847192650 12252339750054788525 6127143775455545547 15613752534572976237 6136412965757327598 8625218515476200779 2443368194671237600 14599519464993210114 10406355149830588188 9165131256774574439 8852900842248725794 17433499403027791514 752082164980554940 14821788921458517446 10567918239000253727 6574555113971578234 11216993535022146917 17587786504591841126 11891054297767061273 2696569364140920941 5125650639029689441 10856320194811614965 811074727355232540 9024769103396151680 13899103138557880660 5135205124895259596 16785672333881501141 1208377016143558323 11083813808196464191 9559135776008437862 2429123052545320074 13349642751052668008 13644556449200215548 11941822385572326678 5762342200786730929 3222316390155611214 10153037413819127535 9827970190032426002 12265617204201658149 14601326514961139774 7757600043620944804 16991264958033950154 1530707397352395640 11208237376903804032 6018113117458481782 2532063871962634736 13476256747293022929 2996588973911695016 8671002761135701550 5339680180041307411 1045184845676019680 15535337845406694567 6380776615226535714 8313161988243868938 8533818313105369878 9995809496586338536 8364860753640184514 3291442945189284380 2803475908000131414 1335621029559090796 11587865528009625518 15509377076251670838 7722331642702995800 5557161264562555403 2082252197539064455 40859101464472253 18370286628782689484 9555642926575653782 9965002698184415612 947662502682291667 15563272203152878001 6931499782911003124 11257741812540325133 10263310360776670074 16994673124808068874 1196850161296212744 16590570465141583486 17573431975743938696 358509812337849838 307075941523633371 1946872174302088485 7945530467132184413 3384711353266051140 10526620267456911355 17498453757217823696 14237460274819777732 1007773947955854078 10719312224345892340 9295154435664961390 14643919575588722747 10664032222516384167 1848299428326034657 11427389525893993404 13548727100124418482 10469132915451317572 634183732299608052 16534353945831687882 4445135889787305871 4038084491556895630 7312871730288733698 1113644031652807916 6558010725397254975 14303769537604194377 5814957031596371572 1628927265858380618 869482067088904308 14561323695251739233 17609105878402620923 12798275688865874718 2884527684716862818 5595262156141010367 8615594784868447803 9911046659924041870 4134449718426723293 16436664380416075994 9316297466853408429 217657824485614028 400239936349901758 170022051976734626 14591649980436431800 16099076350894904369 13451400549483864549 7067617511122046669 17494096049308207932 9394462866736871176 13088898867438962941 4151365569815986663 5984519008380226463 233478527223693644 14284752578537196019 9308619672351460004 14790080435212716396 16643908678631443757 11479039983258943094 8380088347753154660 6082130809154377893 16829388448236441249 16230237209434083097 2029423804322264465 7433774425392684384 8004515024553970518 10446007060805796225 16895639295326872904 4455348761115608230 14220872817396068890 16939212290581673229 12642347074331847376 10224851846078881318 771679995281401618 9265484778078344425 18380184293217074288 16764246515132153042 5505484385373646902 625226684265578649 9682738148948800581 16945957960321668059 17391028453705869997 1436176555789143717 7145631435395097236 8855728366424821316 13482117106201289613 3661602223855991585 991177504899018449 14055652613569405050 14749271259463923134 4855612369432780967 176
next_genome_id: 10100
next_species_id: 101
threshold: 7.2
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 6, 21], [10, 7, 23], [11, 8, 25]]
  splits: [[1, 6, 9], [1, 8, 11], [2, 7, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6616038433972093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1515100838207564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5983391647730882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4904168911485344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18384924482992943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4280559905853916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2092579328964588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9127973423099146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27845640628290375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47942366272719283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0762055977417915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6912781460510702, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08839936456140418, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4991567627735075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.73599909782985, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.010629260615712788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.188838380798096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4710325603222483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04717785146916842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3315893386414298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27209197570887644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4904205846675493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.056571145955608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5423734862081506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7564758734020669, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39005543427248607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3457654907945933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4882711649897207, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1980684567727466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9781347326903006, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43544396655852446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43404400710746804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.73599909782985, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3921333153451821, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23174968486931213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8186221927333028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9865537269258065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04717785146916842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2921448437302256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39497365527723144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7695622584271486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.363421895982411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6099428055863867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27845640628290375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.37477844501292323, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47942366272719283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.585108938822565, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8281998095414334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1687738754643677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3424045904432089, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2741801040704743, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25056785571589346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.73599909782985, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6616038433972093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1515100838207564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6715859545579498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4904168911485344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2511516977917234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4280559905853916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2092579328964588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6976172105898448, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27845640628290375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47942366272719283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.569641552136931, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2939387151026889, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8289610282949755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9078877281663127, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.575203353444749, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7388513602399536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4778095312677024, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8410160128420278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1515100838207564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3249838078647125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04717785146916842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7068228145501787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7695622584271486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2706342125541132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9127973423099146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7564758734020669, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34798247217580364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.252555383536986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4049820338613138, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6912781460510702, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43544396655852446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4991567627735075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5043353394076608, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2264471080590048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20999644063442102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3270457257520175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04717785146916842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.40129036155813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2546505054300714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.056571145955608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0779983130478152, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15383403481592095, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6676774794000648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.635997407822389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1980684567727466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4609699607749405, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15295359193854774, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20730783531525476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.73599909782985, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6548830924591407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1378512828724863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.110703100001932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9382474712895594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5359674368030991, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18384924482992943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0629351779840674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.688310751360017, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6864446244664102, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7564758734020669, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0924510801887053, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3635820598005952, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0530468680348397, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1980684567727466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.546662589570668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4551095929948697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8234264647399616, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2144179836019463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1767539231236046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1465767729302473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3270457257520175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03794791771773148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5257508283568797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.40129036155813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9593403847597097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6210073951053596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10743522918657811, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27845640628290375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1034395639193968, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38554807936415203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.6520136152254636, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6148417736863627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5345248178630624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9429738528794285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4991567627735075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0775884170700436, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.413742720841133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1515100838207564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0466067629599323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5983391647730882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3623032715405614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05300264817668876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18384924482992943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4280559905853916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2092579328964588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9127973423099146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27845640628290375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8340205172812307, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47942366272719283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.304361004354175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6912781460510702, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7445048054753477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4991567627735075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4846005719676492, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6548830924591407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1378512828724863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.902470340216552, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9382474712895594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3698508669316375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3615073149782744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7341483603844052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5758506462318889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9537153824656706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7564758734020669, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4432522600210018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0530468680348397, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1666079300472585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.494771696561457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08769999415508939, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.986949122987282, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6035341472916896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5002590067312653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7917702773876565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3033755982344804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27209197570887644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4904205846675493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.056571145955608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0779983130478152, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5635610887812952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3457654907945933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4882711649897207, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43122253516573567, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1980684567727466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9781347326903006, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7096226878247478, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20730783531525476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8337084504723276, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2144179836019463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9522316260876449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1465767729302473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5983391647730882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4904168911485344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2921448437302256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43301975933701253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2546505054300714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9221437660729137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10743522918657811, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27845640628290375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47942366272719283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0762055977417915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3846542956223913, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12971147848729614, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08839936456140418, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11931876953779885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0775884170700436, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8410160128420278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1515100838207564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7681983385954109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4904168911485344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6581422291806689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4280559905853916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2706342125541132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9051974666272986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27845640628290375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3457654907945933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4882711649897207, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7664457763419833, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.568569534669, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08839936456140418, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4991567627735075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5043353394076608, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4284152068770285, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2608998085417382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1202857781683195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3249838078647125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007825825448731422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6311447524300724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7068228145501787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9452688955547737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.495162069338863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2523174746511163, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0050414680825859, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24612784270796853, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7162936582780581, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.985054770518796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8841347988294533, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1980684567727466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1685638821138489, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20730783531525476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.3901488319417017, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2338621122398281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.102365798523239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8186221927333028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3249838078647125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.025165513195014172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03349257214498974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7068228145501787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1635050527879898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5746417250896068, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2523174746511163, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4851246277487392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19422102394627247, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06906746731625835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0762055977417915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6920378555453096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.21349316823293, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4530151143202721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2798495096265277, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.3901488319417017, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.455143970254606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.466687745646453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2752789710520744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29762174645749817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3387567378964803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.049983209020981745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9452688955547737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1825104795698795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8901683388954229, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27845640628290375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47942366272719283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0762055977417915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3303923152812214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8289610282949755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43544396655852446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3706180020671539, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7387474952559259, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26709430069411244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1515100838207564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8186221927333028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5926524846283914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05859532126056921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2921448437302256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39497365527723144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1635050527879898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.056571145955608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7948945961740113, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27845640628290375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18864341716406186, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47942366272719283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.89133767543417, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1687738754643677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6043369645920135, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4530151143202721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1589934323535545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.73599909782985, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8410160128420278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1515100838207564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5983391647730882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4904168911485344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26466814620300333, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6581422291806689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4280559905853916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2706342125541132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9127973423099146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27845640628290375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47942366272719283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6221200225589962, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5552205374074745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2936692391518747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25121904299959413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4991567627735075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5043353394076608, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.153257594163638, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1515100838207564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9107994526705356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25987511584652423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8935055128515252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09466767635505224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7389477026067794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2092579328964588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6864446244664102, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07153396554505931, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4678389644663407, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8461604490083867, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1980684567727466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43544396655852446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4991567627735075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7387474952559259, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6548830924591407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.20911048276143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.069686778390961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5359674368030991, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6581422291806689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7341483603844052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2706342125541132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9537153824656706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7564758734020669, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5081343797736089, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47942366272719283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.4195254634323984, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1666079300472585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6335307242680708, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.494771696561457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08769999415508939, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5043353394076608, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4080199893557621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1515100838207564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6677982959102586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3270457257520175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5635182219540336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41699950710572636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.40129036155813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2720927061728204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2092579328964588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19373232534388649, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27845640628290375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0646826754916932, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6676774794000648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.635997407822389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6912781460510702, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.849891014507214, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.526417148258772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.461627580558003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.73599909782985, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6616038433972093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0026379468165674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5926524846283914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4904168911485344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2921448437302256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39497365527723144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4280559905853916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.320401815311243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7948945961740113, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27845640628290375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47942366272719283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0762055977417915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13601210906870498, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.752211282088966, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4096399174282506, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2406762222862168, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1589934323535545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.73599909782985, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8272735731526251, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1378512828724863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.047851664311249556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3249838078647125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04717785146916842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41699950710572636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7068228145501787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7695622584271486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6210073951053596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2523174746511163, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7564758734020669, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9523614596372585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6676774794000648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0762055977417915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4135573389302029, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43544396655852446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.38704488850293883, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2364468683154213, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2144179836019463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9522316260876449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1465767729302473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3270457257520175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4904168911485344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18384924482992943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4280559905853916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6210073951053596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10743522918657811, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12604165454372998, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0568836656554041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0762055977417915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9519774365834932, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1687738754643677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5345248178630624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4530151143202721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4991567627735075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5945465805136176, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6548830924591407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1378512828724863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4076067175209483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.132439112887721, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7485133061340064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18384924482992943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7341483603844052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.363421895982411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1045250040708587, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7564758734020669, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9716764046587139, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5881518275468876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0530468680348397, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9280287028314054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.30318287414932354, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3522861762252154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.494771696561457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08769999415508939, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.3901488319417017, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2338621122398281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1378512828724863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7738768854211675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3249838078647125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04717785146916842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4205025136262313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7695622584271486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.363421895982411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9890615086914846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7564758734020669, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6095153095873485, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06906746731625835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.593738841220839, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.070047712045052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1980684567727466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43544396655852446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18807521933828597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.8399600318427503, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6035341472916896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1378512828724863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3249838078647125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07683535958573179, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27209197570887644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7695622584271486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5675022729268409, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0779983130478152, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7564758734020669, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3457654907945933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4882711649897207, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6546342561544016, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1980684567727466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18767016199243539, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20730783531525476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.3901488319417017, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2338621122398281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1378512828724863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.537821354504991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3249838078647125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04717785146916842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7068228145501787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7695622584271486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.363421895982411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2523174746511163, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7564758734020669, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06906746731625835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0762055977417915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1980684567727466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43544396655852446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5038521316989671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.3901488319417017, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2144179836019463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1378512828724863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7310793315219098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3249838078647125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04717785146916842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2921448437302256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7112473171419316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0008202783292486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6210073951053596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2523174746511163, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9072287785528772, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.27706430035566704, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06906746731625835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0762055977417915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1602893363099981, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4810114356129689, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8348126929793189, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43544396655852446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.381095044635836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.3901488319417017, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2338621122398281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6804409805046001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.531816070328021, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9107994526705356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04717785146916842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48291066665204974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0151134479863657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.363421895982411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7120649200256899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27845640628290375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21408478703184264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6389107130482103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3303923152812214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1980684567727466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4883858027351148, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43544396655852446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3582616511476914, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7387474952559259, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6616038433972093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1515100838207564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.062545376105811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4904168911485344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6581422291806689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4280559905853916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3128121597685123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6976172105898448, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27845640628290375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7320652831814648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6022544034449113, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.654210818930752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6912781460510702, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08839936456140418, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4991567627735075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7778970708911088, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6616038433972093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1515100838207564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.112052569373929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.75393851404615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8001839268143459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08279273099320744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9067979242315163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2092579328964588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.900201100472208, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3700468318712216, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47942366272719283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0762055977417915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1687738754643677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3424045904432089, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36360947967899127, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.389652577615485, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.73599909782985, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2144179836019463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9522316260876449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1465767729302473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3270457257520175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03794791771773148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2921448437302256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.40129036155813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2212063792024905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6210073951053596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10743522918657811, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27845640628290375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.546741574727773, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6676774794000648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9511312894158, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1687738754643677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6199160553150784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4530151143202721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4991567627735075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8400830295897806, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9768171794717283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1378512828724863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.050593404232009975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5359674368030991, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4566299187328189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6538090341965874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7341483603844052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.363421895982411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9537153824656706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9227129066626771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4432522600210018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0530468680348397, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1666079300472585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5782277306739627, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9708724847526373, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.3901488319417017, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2144179836019463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9522316260876449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1465767729302473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4039489611458834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03794791771773148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2371337710965302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.40129036155813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2546505054300714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9921848752505467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10743522918657811, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27845640628290375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1034395639193968, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6676774794000648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6833205195551877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1687738754643677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5345248178630624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4530151143202721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4991567627735075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.37398276168477484, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4080199893557621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9522316260876449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.047851664311249556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3270457257520175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9090974979721622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41699950710572636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6155296387373534, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2546505054300714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6210073951053596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04349544904117983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4925618460978743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9523614596372585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1561914241935167, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.189679213833232, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8442215115402099, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.849891014507214, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.526417148258772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24608518450972822, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.376927878024386, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6616038433972093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.843349619670052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.117465265011584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4904168911485344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17786545730896475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9197273285671584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8219893243087517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2402720146322423, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6976172105898448, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9957503608522849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7210470348141634, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03701647274013137, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0762055977417915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8289610282949755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08839936456140418, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43796496717770717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.73599909782985, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6616038433972093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2434344991937034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3270457257520175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4904168911485344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43301975933701253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.674218953121321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2092579328964588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04349544904117983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27845640628290375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7363572663130697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.635997407822389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8289610282949755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.526417148258772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.016801759613935152, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.73599909782985, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6548830924591407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0897726004165615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.047851664311249556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9382474712895594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41464912109404023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41699950710572636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.40129036155813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2546505054300714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.363421895982411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9537153824656706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.01637663053077304, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1500820588625358, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6676774794000648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3885625803665547, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2946920383837274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7762312070708941, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.526417148258772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.461627580558003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.376927878024386, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6616038433972093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1515100838207564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5983391647730882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4904168911485344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8522083247428146, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9452688955547737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2092579328964588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30019238898641853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7294784264651406, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47942366272719283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0762055977417915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9139518865284686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8289610282949755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5526189482415707, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08839936456140418, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21888053480990466, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.73599909782985, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.05305873001307046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1378512828724863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9382474712895594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5359674368030991, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18384924482992943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7695622584271486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3118008369449847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2523174746511163, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7564758734020669, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.763063850502504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0530468680348397, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7583055772179172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1666079300472585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43544396655852446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20730783531525476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2466288508326833, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0657732379287177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7941743836595565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1465767729302473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3270457257520175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42870801834719935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6480559277505245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.40129036155813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2546505054300714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43230184143020345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10743522918657811, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27845640628290375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1034395639193968, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6676774794000648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.303929583976235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9338200647227403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5345248178630624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4530151143202721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1998873552514312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0775884170700436, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6548830924591407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5706174381307294, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8369360649791813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5983391647730882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.092987385782532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6581422291806689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7341483603844052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2706342125541132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0461690892025364, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08097575037581373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3199676404211501, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47942366272719283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0762055977417915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6912781460510702, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3081343217454879, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.03558306625692074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5043353394076608, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6616038433972093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.45545111921154924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5983391647730882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04717785146916842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5379212489578847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5343125892480216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.056571145955608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3009321995785699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27845640628290375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.023901927615591623, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0762055977417915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7355563625091404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08839936456140418, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20730783531525476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4220251156399963, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2144179836019463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8230490310978451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1465767729302473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3270457257520175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03794791771773148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41699950710572636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7967778221731184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9936842658910905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6210073951053596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5083479144860845, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5120557873607945, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9523614596372585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0375867050078413, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.635997407822389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.977219435030944, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8347393871501845, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6360191760042689, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.526417148258772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4991567627735075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.252110564259397, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2338621122398281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1515100838207564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.851578923292988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3249838078647125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4904168911485344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7068228145501787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4280559905853916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.363421895982411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2523174746511163, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5672764279717695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47942366272719283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0762055977417915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5263715847130849, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6912781460510702, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43544396655852446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2328996320283782, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2634890802627718, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6616038433972093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1378512828724863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4276091210856743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6239979127140772, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18384924482992943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0234938444823838, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.363421895982411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4742961638577011, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27845640628290375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4432522600210018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0530468680348397, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8289610282949755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.494771696561457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08769999415508939, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.73599909782985, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6035341472916896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03969465800578742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3078095685459092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04717785146916842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38307639882678585, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.02483043246483957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4904205846675493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.056571145955608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7940368087462375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.564123537388939, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4755806327129315, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4882711649897207, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632194199191405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1980684567727466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9781347326903006, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43544396655852446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20730783531525476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.73599909782985, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6616038433972093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1515100838207564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5983391647730882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23369366230330324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34629537831086415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43301975933701253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9452688955547737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2092579328964588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6976172105898448, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5074202047508347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47942366272719283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0762055977417915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8289610282949755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5506657195704265, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3191917072931177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.73599909782985, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2144179836019463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9243371418467973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1465767729302473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3270457257520175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6997704364729793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2921448437302256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.40129036155813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2546505054300714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6210073951053596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08899676758089065, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23130847621927592, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9733545464457938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8163095842713026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5635532018559872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41607930191913506, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3761465127665775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5345248178630624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4530151143202721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4991567627735075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1868868872850648, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.003261275809809, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1378512828724863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9382474712895594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5359674368030991, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14005377776368466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18384924482992943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7341483603844052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.816376233816321, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9127973423099146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7564758734020669, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4432522600210018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0530468680348397, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7362804976759169, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1666079300472585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2619180417302782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08839936456140418, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4991567627735075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.28947528888772, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.09646734044183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.010468545404063612, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8186221927333028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9382474712895594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7501471234859595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18384924482992943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9584804611720152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8106576909162881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9537153824656706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41024990497801617, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5017899447346852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0530468680348397, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1687738754643677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9784320969866415, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.494771696561457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1589934323535545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.838656550438789, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6548830924591407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1515100838207564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.415980288543497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9382474712895594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5359674368030991, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11168919326254212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18384924482992943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9452688955547737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.363421895982411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9537153824656706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5566584792661664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4432522600210018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0762055977417915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08739084148950244, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.807307504323798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5853816213122669, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08769999415508939, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.73599909782985, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6035341472916896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6812524047845278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7060146824837088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.012367315725762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04717785146916842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32401979060471875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27209197570887644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2614830069321172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.056571145955608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0779983130478152, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7564758734020669, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3457654907945933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7719044213020816, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1980684567727466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9781347326903006, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18278704783994926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03698231952065695, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.73599909782985, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2293525034816986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.77636477110846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16967084990769266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9498572360490621, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0460301655883764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.401328013938191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3459101492520201, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6268352995800915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7753870377438694, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3763097378978117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5006947694264401, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8362556537000793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6088464481070432, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04991150281469833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32741457806038654, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8352959431994729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9206647361911053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6998835686590448, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457514143256214, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7668993536067241, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.3719532863323005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3398574597580557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3409180698173484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0460301655883764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.401328013938191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3459101492520201, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09950466225827959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3953710615419976, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4674582390637407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6026912976517333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1515471363125407, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9247797341844071, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04991150281469833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4122348578628238, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7789786069055686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.26517921831732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5348707044585758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.34207300734068014, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5704032619012862, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.77636477110846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1291472321115209, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.799686854382966, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.559214653881397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.401328013938191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05241516805841473, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.685932489733469, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7753870377438694, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2068887139305331, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.27920233266811884, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8686118047219019, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0933637290413403, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3729589411760498, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3419173164332632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8352959431994729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5333178563521157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3158966623593067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457514143256214, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.651329596555046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.77636477110846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16967084990769266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2440739477573624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.792851172854137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2864190133345432, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.557948275709052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6058934614213709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7753870377438694, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.251909020500663, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2435909360113684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7743247389804162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14065026211153842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8974685173936595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46993364786396635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8352959431994729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2689433096842384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6998835686590448, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457514143256214, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.594751486904962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.243018088103619, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16967084990769266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9922805759854281, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1701734986230545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1466407313548848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17861198262102304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8086456345130155, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0885388893467627, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6800345631425395, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32721657774372415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.49636956490749934, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2209990843254125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06088681119343435, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.476646709317495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.509395293195138, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9206647361911053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7381621241292518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.016428827167273785, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8010112763746076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.998375287850705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16967084990769266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6330660111011186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5765130501513225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4246720333710188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17861198262102304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6268352995800915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8088248780573251, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9792600939271071, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5006947694264401, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8362556537000793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.057267008060803204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04991150281469833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15603894361066328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.489457558770715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.26517921831732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.05604900626188691, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.34207300734068014, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.190537353113056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.998375287850705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16967084990769266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3409180698173484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6231291287026037, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4246720333710188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17861198262102304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6268352995800915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5492580381733432, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9792600939271071, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5006947694264401, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2713814839482596, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1368044119936444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04991150281469833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2885464934294299, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8352959431994729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6137904825234455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.99375102529057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24398205981616916, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.394082621690011, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.243018088103619, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5217091140865567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0260953978228398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6231291287026037, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4246720333710188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17861198262102304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9008554649832213, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0885388893467627, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9792600939271071, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32721657774372415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3019322969590623, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.057267008060803204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04991150281469833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.476646709317495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.103117437160828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.26517921831732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4221466784829633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.35861550644752177, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.390046289001967, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.77636477110846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0039070347997943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2440739477573624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0460301655883764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1466407313548848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21372670115066553, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6268352995800915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7753870377438694, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3139371123167538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.559150506030572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4192443816795262, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5352787950132509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04991150281469833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32741457806038654, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.096419116219915, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9206647361911053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7381621241292518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457514143256214, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8010112763746076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9236030550100933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3101210838234286, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1084008240743832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6231291287026037, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28214343803840936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.011149545893021362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6268352995800915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6589117936212294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9136384386174063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5006947694264401, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2108654675157844, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.057267008060803204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8944646404610082, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1462823612584951, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8352959431994729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9051863487475558, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0061827871462874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.34207300734068014, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8010112763746076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4372639897259618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.43698658954238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18092833991636598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6905439603736265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8208674720688673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4246720333710188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.557948275709052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6268352995800915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6589117936212294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2473432793368202, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8496392606844292, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4994516249821346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.057267008060803204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04991150281469833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15603894361066328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8352959431994729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.142321773128134, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6998835686590448, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457514143256214, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8010112763746076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.998375287850705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1317239659626958, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9990310439262772, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0460301655883764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4246720333710188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1886356664400141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8158979206589771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6589117936212294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4960131010449165, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3021220797159979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8362556537000793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23969726433747995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4130860998383581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15603894361066328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8352959431994729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4306214440764835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6703064395043277, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6284298365728247, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6005753668959004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.40163702518580785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3923762449830277, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0039310182849488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6008056233517233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5949222262247504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39586159377787444, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6452120646879489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9552062873824704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02190681653327664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30185901564924167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6368439308386014, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3416669917383032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0933637290413403, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7077989704013872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.682911592960037, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.214525773619962, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.45820173123452923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8591878372189636, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6441166924447367, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8283840729246195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.031721027666459456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.77636477110846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16967084990769266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2440739477573624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0460301655883764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.401328013938191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8189481831769716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5783904565621257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7753870377438694, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3139371123167538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.559150506030572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8362556537000793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.057267008060803204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.046953654736479264, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15603894361066328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.096419116219915, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7863900526463556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6998835686590448, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457514143256214, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6583932087202315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4065941191433011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9236030550100933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16967084990769266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0310192426450533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0460301655883764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1466407313548848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17861198262102304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8086456345130155, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.304771392655503, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3440793077974196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6241553068700278, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.41649601182900603, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5516207276119753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06088681119343435, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.476646709317495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6069732482507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9507812344030615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6998835686590448, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.016428827167273785, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2776090014434702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3923762449830277, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3398574597580557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.691543395482026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0460301655883764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03108730882748889, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09033281274234628, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09950466225827959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5071510945225131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2946028405535829, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0135057100315512, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7661120252281581, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0933637290413403, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04991150281469833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07070509531978164, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.695036647602732, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.26517921831732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12242545856137044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.34207300734068014, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.046416702575215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2457237266638186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.77636477110846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16967084990769266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7784949933649767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0460301655883764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.401328013938191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3244747831193508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6268352995800915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7753870377438694, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3763097378978117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5006947694264401, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8362556537000793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6088464481070432, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04991150281469833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34172826022543146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7103329900766981, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9206647361911053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6998835686590448, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457514143256214, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1727720586610086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2492818126707055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9236030550100933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4439581925092253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9498572360490621, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8700873792923507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.401328013938191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.481459575917904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6268352995800915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.304771392655503, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6722164427623778, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6241553068700278, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3128310940796513, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6088464481070432, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04991150281469833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32741457806038654, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7909289010104699, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9206647361911053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6998835686590448, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457514143256214, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8010112763746076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3923762449830277, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49443119295466387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6008056233517233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6231291287026037, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4246720333710188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25385020752263077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6268352995800915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0428330020885461, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2946028405535829, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6368439308386014, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1898399972942469, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.057267008060803204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6065006937325137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0110504994242304, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6069732482507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.26517921831732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0296491395111609, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6441166924447367, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4999136117232834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.998375287850705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16967084990769266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3409180698173484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6271701834646173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4246720333710188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17861198262102304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6268352995800915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6589117936212294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9792600939271071, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5006947694264401, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8362556537000793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.057267008060803204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11006643422930015, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19070978259568633, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4916909256503068, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.26517921831732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3235075829305938, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.34207300734068014, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.220287048455835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8657754639611382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3923762449830277, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10906358992160459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3409180698173484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0460301655883764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.401328013938191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8195014411303484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09950466225827959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5032006833600704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7668582622731708, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6368439308386014, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34936446180680064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2532993447742229, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04991150281469833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0110504994242304, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6069732482507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0280144067247559, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8591878372189636, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6441166924447367, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.651329596555046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6201953107476383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.243018088103619, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13658331018873954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.014791350413167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0460301655883764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27615137241309484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.557948275709052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8086456345130155, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7753870377438694, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6800345631425395, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32721657774372415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8362556537000793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6088464481070432, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.549873805104888, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46993364786396635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8352959431994729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9206647361911053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6998835686590448, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.016428827167273785, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.384062153692026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.40163702518580785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1042780608760738, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7132368965459058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4384363703298729, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.559214653881397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0418547332714831, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.317623982420165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6268352995800915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47502849791663265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2946028405535829, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6368439308386014, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2108654675157844, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5516207276119753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8944646404610082, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0110504994242304, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5617122864421569, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0586074666816911, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6998835686590448, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6441166924447367, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6583932087202315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8129278675793814, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6793152462449419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9498572360490621, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0460301655883764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0418547332714831, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3459101492520201, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13234312118148328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3015363056435816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3763097378978117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28250781254514223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2108654675157844, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5516207276119753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8944646404610082, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32741457806038654, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.790966562677298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9058414858107527, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6998835686590448, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457514143256214, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7668993536067241, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.3719532863323005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3398574597580557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3409180698173484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.057607054770513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1466407313548848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.00907386001590535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8603742796064471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1871200047583867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4674582390637407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6580040904251536, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8362556537000793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.432792415752418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04991150281469833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07070509531978164, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6657031630314363, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2097180314652167, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7381621241292518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37500376455128737, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7668993536067241, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.998375287850705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16967084990769266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3409180698173484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8040364497104413, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4246720333710188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5896502460843106, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6268352995800915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.898690247004907, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4674582390637407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0135057100315512, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8362556537000793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9247797341844071, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04991150281469833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37282750825630395, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7789786069055686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.26517921831732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.99375102529057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6345496290368364, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7668993536067241, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.40163702518580785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0910849707249217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3398574597580557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3409180698173484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0460301655883764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03108730882748889, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.042314458919886055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09950466225827959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8019698988679927, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4674582390637407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6368439308386014, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1898399972942469, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0420798788410761, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6065006937325137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07070509531978164, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.127120350930096, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0280144067247559, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8591878372189636, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.34207300734068014, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3959638289226204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.40163702518580785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.339828675587637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5605214349698056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3409180698173484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0460301655883764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1939771606256238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7013698308098514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9552062873824704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5423593272963319, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6496465180801264, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32721657774372415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.41719666292165797, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0933637290413403, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6065006937325137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15603894361066328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.235948142257726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6861035016097785, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1902677394147927, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457514143256214, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.594751486904962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.243018088103619, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5605214349698056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9498572360490621, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0460301655883764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.401328013938191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17861198262102304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.685932489733469, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0885388893467627, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6800345631425395, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.27920233266811884, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8362556537000793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0933637290413403, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06088681119343435, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.476646709317495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.509395293195138, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9206647361911053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3158966623593067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457514143256214, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5091266107388672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8467967605912188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.619524482611268, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5605214349698056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.300876149182432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.559214653881397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.401328013938191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7013698308098514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8186780001475913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7753870377438694, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2068887139305331, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.27920233266811884, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18708667215194863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0933637290413403, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.101869099693633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3419173164332632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8352959431994729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9206647361911053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3158966623593067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457514143256214, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2294627620498244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.004692321348413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.77636477110846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16967084990769266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3409180698173484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.007359936752409, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1466407313548848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1349647744881688, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49451695274229834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1871200047583867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4674582390637407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.559150506030572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8468344550660307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9247797341844071, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9566827012045578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07070509531978164, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.844288501212478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2097180314652167, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0811566283131588, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457514143256214, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.621608461522135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.945231434550856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.243018088103619, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6793152462449419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9498572360490621, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.068197613677098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1181719912511325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17861198262102304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1792009454673908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6053906043675261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6800345631425395, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32721657774372415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0861179685328816, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5516207276119753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5458609117214297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32741457806038654, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6069732482507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9507812344030615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6931809796592125, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457514143256214, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2293525034816986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.3719532863323005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3398574597580557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9498572360490621, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.559214653881397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8591311998627171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3459101492520201, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2703549450319274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15581796916285529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3408344185157866, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8410820403021617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5678208468498113, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0933637290413403, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04991150281469833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07070509531978164, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1778894131440913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2563929661591398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3158966623593067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8832949303357484, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.284755522501077, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4237351663668911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.457017617347386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3896588571139385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04065750062519191, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.2361434987332682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.707926517828561, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.557948275709052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.027326819297645022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7753870377438694, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2473432793368202, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8496392606844292, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8362556537000793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6088464481070432, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7059378748888883, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.28367913773989706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8352959431994729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.142321773128134, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6998835686590448, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457514143256214, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.384062153692026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.242282658226267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16967084990769266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2440739477573624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0460301655883764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1466407313548848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6772161135464483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8906523767114869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1374562781002935, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6800345631425395, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32721657774372415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8362556537000793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6907751786850617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06088681119343435, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15603894361066328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.210729539059839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9206647361911053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7381621241292518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457514143256214, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8010112763746076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2993926657450086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.998375287850705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16967084990769266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5780545587526498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6231291287026037, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4246720333710188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3459101492520201, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09950466225827959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6589117936212294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3721345894345611, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7848694692738558, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2257292968748208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.06316825870531073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5151715284090654, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37137023097394883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7880633347199917, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.592551702338117, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8680442729545754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6295766082061254, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8010112763746076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17298427198275246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.395941646949284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16967084990769266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2440739477573624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6231291287026037, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4246720333710188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3459101492520201, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3130214940201219, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1374562781002935, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3721345894345611, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32721657774372415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2257292968748208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6907751786850617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1987664443536732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6134859225528715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7880633347199917, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3621868409474276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8680442729545754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6295766082061254, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.384062153692026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.242282658226267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16967084990769266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.428948074531575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0460301655883764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14029396711274478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6772161135464483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9985067111675523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1374562781002935, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6800345631425395, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32721657774372415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8362556537000793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.588242776544264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.35313822613254775, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11076521196044323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.210729539059839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0211100262722406, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2754015877691707, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9456232878404951, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0796020713179963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.242282658226267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2701853968302377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2440739477573624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0460301655883764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6176782895251876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1527716785626415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8906523767114869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1374562781002935, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5640399650821184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32721657774372415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8362556537000793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5516564237411449, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.12297800611660199, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15603894361066328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.201720436568324, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9206647361911053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7381621241292518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457514143256214, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8010112763746076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.242282658226267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16967084990769266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5780545587526498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6231291287026037, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1466407313548848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1802214987286894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.40024708717514135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24031200541001208, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6800345631425395, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32721657774372415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2257292968748208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5036568404201544, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2821261609948196, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15603894361066328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.210729539059839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9206647361911053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8680442729545754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457514143256214, enabled: true}
  - id: 10094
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2904025922980042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17298427198275246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.998375287850705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7049827709818649, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6438762944191982, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6231291287026037, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4246720333710188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3459101492520201, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09950466225827959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4133939931048103, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1541426790849278, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.690380272991431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2257292968748208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5036568404201544, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12931706124475323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07362298603009472, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7880633347199917, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.592551702338117, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8680442729545754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6295766082061254, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.384062153692026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.004630472198384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7240303037998064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2440739477573624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6222862339389144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1466407313548848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6772161135464483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7607970211353081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0892952534120268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6800345631425395, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32721657774372415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8362556537000793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0782160361157547, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11414038890125222, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15603894361066328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.210729539059839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9206647361911053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7381621241292518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457514143256214, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.093038922254014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17298427198275246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.754018414630881, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16967084990769266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5780545587526498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.2557100825116616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4246720333710188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3459101492520201, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14158711092186077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8481373287874274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6800345631425395, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5800806100677898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8481819656930545, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5036568404201544, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04991150281469833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15603894361066328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.210729539059839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.592551702338117, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.946571978242884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6295766082061254, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4631994553051357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6026995199334532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.6242775817256465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16967084990769266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5780545587526498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6231291287026037, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4246720333710188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3459101492520201, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4287246257868703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6589117936212294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1613797892486462, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5800806100677898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2257292968748208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5036568404201544, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04991150281469833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07362298603009472, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7880633347199917, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.668646537890708, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8680442729545754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1017051428819686, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.384062153692026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.242282658226267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16967084990769266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2440739477573624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.113634771923574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1466407313548848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6772161135464483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05325137601482899, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1374562781002935, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6800345631425395, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32721657774372415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8362556537000793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0953697245227225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06088681119343435, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7074247525933623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.210729539059839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9206647361911053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5939899359283545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457514143256214, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.384062153692026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.242282658226267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.017664148181701256, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2440739477573624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.027942716041374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1466407313548848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6772161135464483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8906523767114869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1374562781002935, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6800345631425395, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32721657774372415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8362556537000793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6907751786850617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.900306312302743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1949117645518042, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.210729539059839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9206647361911053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.964973340204948, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457514143256214, enabled: true}
species:
  - id: 60
    best_fitness: 10
    last_improved: 64
    created: 53
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053]
    representative:
      id: 9920
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.33634198689717737, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6515523585423022, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.12825113433689564, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.2009891542669906, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.29762174645749817, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2776688934196253, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.18384924482992943, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.5206129408901945, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.056571145955608, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.31541233299293203, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6247752889623336, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.018202720423555883, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.05684206506711714, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.163066484944186, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.3303923152812214, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.249252319012081, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.001146317489829, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.43544396655852446, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.4991567627735075, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.73599909782985, enabled: true}
  - id: 86
    best_fitness: 9.781326552264423
    last_improved: 92
    created: 80
    members: [10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10067, 10068, 10070, 10071, 10072, 10073, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9980
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.029533486425156, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -4.77636477110846, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.16967084990769266, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.2440739477573624, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.0460301655883764, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.1466407313548848, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.17861198262102304, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5783904565621257, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.50473288425544, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.705042207779073, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.32721657774372415, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8362556537000793, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.057267008060803204, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.48124508535019, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.15603894361066328, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.210729539059839, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.9206647361911053, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.1618418214564046, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7457514143256214, enabled: true}
  - id: 95
    best_fitness: 2.204055630297063
    last_improved: 99
    created: 96
    members: [10069]
    representative:
      id: 9992
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.8010112763746076, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7977235832715902, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -4.591798527769374, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.16967084990769266, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.18845729027635594, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.0460301655883764, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.09601053779213298, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3459101492520201, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6268352995800915, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.6589117936212294, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9792600939271071, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0135057100315512, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8362556537000793, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.2636569788346266, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.04991150281469833, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.46122632487827475, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.371363509031995, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.9382498223192266, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.99375102529057, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.34207300734068014, enabled: true}
  - id: 99
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10007]
    representative:
      id: 10007
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.2144179836019463, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1767539231236046, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.1465767729302473, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3270457257520175, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.03794791771773148, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.5257508283568797, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.40129036155813, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9593403847597097, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6210073951053596, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.10743522918657811, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.27845640628290375, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.1034395639193968, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.38554807936415203, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.6520136152254636, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5896083380551224, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.6148417736863627, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5345248178630624, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9429738528794285, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.4991567627735075, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.0775884170700436, enabled: true}
  - id: 100
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10066, 10074]
    representative:
      id: 10066
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.6005753668959004, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.40163702518580785, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.3923762449830277, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.0039310182849488, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6008056233517233, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5949222262247504, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.39586159377787444, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6452120646879489, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9552062873824704, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.02190681653327664, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.30185901564924167, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6368439308386014, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3416669917383032, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0933637290413403, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.7077989704013872, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.682911592960037, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.214525773619962, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.45820173123452923, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8591878372189636, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6441166924447367, enabled: true}
champion:
  fitness: 10
  generation: 5
  genome:
    id: 573
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.159907453967626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5643372504179516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9623832089342467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21043594126290158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9335535051257474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06771805877717624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3227386169770077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7645241467566726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6472935382185243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15584301043787874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.38680864825528083, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07922481115274582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8024669893995385, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.41024725658619654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.011316359246824281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5509180098710003, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.503234802674252, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8002838241064153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5624143132738317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.42830553191683607, enabled: true}
history:
  - [0, 0.21086995552248972, 0.002271110888016543, 0.02100567921290847, 0, 88, 4, 5.7, 20, 0]
  - [1, 0.6554820994566741, 0.012958537699796354, 0.07742864013807488, 0, 130, 6, 6, 20, 0]
  - [2, 0.6554820994566741, 0.010565255779309193, 0.07479160571099734, 0, 200, 3, 5.7, 20, 0]
  - [3, 2.5418848611607543, 0.10139180929723075, 0.41762355728331446, 0, 315, 8, 6, 20, 0]
  - [4, 7.2546341060364945, 0.5459463209291721, 1.4526306182373065, 0, 491, 4, 5.7, 20, 0]
  - [5, 10, 0.8134786976829428, 1.8454907313598952, 0, 573, 2, 5.4, 20, 0]
  - [6, 10, 1.0246044644841183, 2.145890557052073, 0, 655, 7, 5.7, 20, 0]
  - [7, 10, 0.9325546079792124, 1.9241413029393077, 0, 738, 6, 6, 20, 0]
  - [8, 10, 0.9443902157032923, 1.8548214441855781, 0, 825, 6, 6.3, 20, 0]
  - [9, 10, 1.276148346491625, 2.308711530942818, 0, 919, 5, 6.3, 20, 0]
  - [10, 10, 1.547860160741783, 2.4130396158273855, 0, 1030, 7, 6.6, 20.01, 0.01]
  - [11, 10, 1.221448202917901, 2.0746634970747895, 0, 1100, 8, 6.8999999999999995, 20, 0]
  - [12, 10, 1.493376789900861, 2.309444498481306, 0, 1200, 7, 7.199999999999999, 20, 0]
  - [13, 10, 1.2407315892230684, 2.2336450987184833, 0, 1300, 6, 7.499999999999999, 20, 0]
  - [14, 10, 1.6941806614333377, 2.7238407795423023, 0, 1400, 8, 7.799999999999999, 20.01, 0.01]
  - [15, 10, 1.730383659702615, 2.8472242741295566, 0, 1543, 5, 7.799999999999999, 19.99, 0]
  - [16, 10, 1.3316569834356573, 2.214989958164766, 0, 1600, 6, 8.1, 20.01, 0.01]
  - [17, 10, 1.5520653545329295, 2.262662623605194, 0, 1759, 4, 7.8, 20, 0]
  - [18, 10, 1.5223927458219857, 2.2570739618433215, 0, 1883, 4, 7.5, 20, 0]
  - [19, 10, 1.6046729032910836, 2.3608558862788844, 0, 1961, 3, 7.2, 20, 0]
  - [20, 10, 1.9237405214078032, 2.379380217207954, 0, 2027, 3, 6.9, 20, 0]
  - [21, 10, 1.455545489654233, 2.324429124061582, 0, 2136, 4, 6.6000000000000005, 20, 0]
  - [22, 10, 1.5797600170403405, 2.282657215832701, 0, 2220, 4, 6.300000000000001, 20, 0]
  - [23, 10, 1.948324057991153, 2.5411878411315456, 0, 2310, 6, 6.6000000000000005, 20, 0]
  - [24, 10, 2.2883105507782617, 2.85591044887454, 0, 2410, 3, 6.300000000000001, 20, 0]
  - [25, 10, 1.7912515836087284, 2.4290847715047676, 0, 2500, 5, 6.300000000000001, 20, 0]
  - [26, 10, 2.004214362903115, 2.6525266391516467, 0, 2600, 5, 6.300000000000001, 20, 0]
  - [27, 10, 1.9267197981707804, 2.6813867890801855, 0, 2700, 5, 6.300000000000001, 20, 0]
  - [28, 10, 1.8538013210854816, 2.511777080097562, 0, 2800, 7, 6.6000000000000005, 20, 0]
  - [29, 10, 1.7739841604420734, 2.5965567859185286, 0, 2900, 6, 6.9, 20, 0]
  - [30, 10, 2.0394706160159943, 2.646277394349443, 0, 3000, 4, 6.6000000000000005, 20, 0]
  - [31, 10, 1.9395571056679495, 2.637047506968656, 0, 3100, 6, 6.9, 20, 0]
  - [32, 10, 2.173053224647406, 2.637519600087029, 0, 3200, 4, 6.6000000000000005, 20, 0]
  - [33, 10, 1.825589068562339, 2.836848171971945, 0, 3300, 6, 6.9, 20, 0]
  - [34, 10, 1.5576066848879455, 2.699831964447616, 0, 3400, 6, 7.2, 20, 0]
  - [35, 10, 1.657121787071583, 2.653057495228262, 0, 3500, 7, 7.5, 20, 0]
  - [36, 10, 1.4441236323021511, 2.5894312503238504, 0, 3600, 8, 7.8, 20, 0]
  - [37, 10, 1.695343278471867, 2.8106829970346263, 0, 3700, 7, 8.1, 20, 0]
  - [38, 10, 2.683143070952623, 3.346335115552478, 0, 3800, 7, 8.4, 20, 0]
  - [39, 10, 2.638349353193557, 3.3437211640951077, 0, 3900, 6, 8.700000000000001, 20, 0]
  - [40, 10, 2.4371723335427076, 3.078574237463259, 0, 4000, 5, 8.700000000000001, 20, 0]
  - [41, 10, 2.0104814451542223, 3.008735010690227, 0, 4100, 5, 8.700000000000001, 20, 0]
  - [42, 10, 1.566518795695012, 2.7270984292093976, 0, 4200, 5, 8.700000000000001, 20, 0]
  - [43, 10, 2.2584306227072175, 3.1036814495553733, 0, 4300, 5, 8.700000000000001, 20, 0]
  - [44, 10, 1.8553842905556024, 2.8878724156542703, 0, 4400, 5, 8.700000000000001, 20, 0]
  - [45, 10, 1.8674341925235265, 2.7883476294434915, 0, 4500, 4, 8.4, 20, 0]
  - [46, 10, 2.3284965570597036, 3.028999111151745, 0, 4624, 4, 8.1, 20, 0]
  - [47, 10, 1.9771292309171256, 2.7318454033486548, 0, 4700, 2, 7.8, 20, 0]
  - [48, 10, 1.6636042627097867, 2.628214794458701, 0, 4800, 3, 7.5, 20, 0]
  - [49, 10, 2.234894531485572, 3.0562859889702136, 0, 4900, 8, 7.8, 20, 0]
  - [50, 10, 1.3432091399322064, 2.3492384744898733, 0, 5000, 5, 7.8, 20, 0]
  - [51, 10, 1.7758660613458814, 2.4039966432400863, 0, 5100, 5, 7.8, 20, 0]
  - [52, 10, 2.007654099409287, 2.64405602256487, 0, 5200, 4, 7.5, 20, 0]
  - [53, 10, 1.2886251067980499, 2.070415433213868, 0, 5300, 7, 7.8, 20, 0]
  - [54, 10, 1.3454310876193833, 2.1722921966280624, 0, 5400, 6, 8.1, 20, 0]
  - [55, 10, 1.7361139331975468, 2.4811874325008243, 0, 5549, 5, 8.1, 20, 0]
  - [56, 10, 1.3706921421140397, 2.323997877265697, 0, 5638, 4, 7.8, 20, 0]
  - [57, 10, 1.8923449175815146, 2.658974300902668, 0, 5700, 4, 7.5, 20, 0]
  - [58, 10, 1.6802310768378148, 2.673990785912494, 0, 5800, 7, 7.8, 20, 0]
  - [59, 10, 1.7645184830368619, 2.5113311409067194, 0, 5900, 7, 8.1, 20, 0]
  - [60, 10, 1.7815555428865693, 2.492803684535503, 0, 6000, 6, 8.4, 20, 0]
  - [61, 10, 1.44875321517176, 2.620952242259079, 0, 6100, 5, 8.4, 20, 0]
  - [62, 10, 1.6150002028776742, 2.501921905110817, 0, 6200, 4, 8.1, 20, 0]
  - [63, 10, 1.4188405369808856, 2.248615802518828, 0, 6300, 6, 8.4, 20, 0]
  - [64, 10, 1.4948976180261244, 2.641509307549652, 0, 6400, 4, 8.1, 20, 0]
  - [65, 10, 1.6218380109641808, 2.5132448946057475, 0, 6500, 6, 8.4, 20, 0]
  - [66, 10, 1.6717508469279054, 2.5114833099393894, 0, 6600, 6, 8.700000000000001, 20, 0]
  - [67, 10, 1.5353630145715862, 2.4844660210436924, 0, 6700, 6, 9.000000000000002, 20, 0]
  - [68, 10, 1.7605502699568805, 2.720660972431774, 0, 6800, 6, 9.300000000000002, 20, 0]
  - [69, 10, 1.601959245211836, 2.2733382618523774, 0, 6900, 4, 9.000000000000002, 20, 0]
  - [70, 10, 1.9863626713493578, 2.710448366105496, 0, 7000, 3, 8.700000000000001, 20, 0]
  - [71, 10, 1.6403828691224387, 2.3986617796914738, 0, 7100, 4, 8.4, 20, 0]
  - [72, 10, 1.550250957237853, 2.4527480100940418, 0, 7200, 5, 8.4, 20, 0]
  - [73, 10, 1.701956413676598, 2.5432115517229614, 0, 7300, 5, 8.4, 20, 0]
  - [74, 10, 1.8286476918741443, 2.6368962902639383, 0, 7400, 4, 8.1, 20, 0]
  - [75, 10, 2.347511045597723, 2.750589251976432, 0, 7539, 2, 7.8, 20, 0]
  - [76, 10, 1.9991483973010384, 2.903770319851123, 0, 7639, 4, 7.5, 20, 0]
  - [77, 10, 1.9941446892883774, 2.557777512133174, 0, 7718, 5, 7.5, 20, 0]
  - [78, 10, 2.037228571428528, 2.6028472569957994, 0, 7824, 5, 7.5, 20, 0]
  - [79, 10, 2.1804688161973447, 2.8041065515006935, 0, 7923, 7, 7.8, 20, 0]
  - [80, 10, 2.2800071152139165, 2.9650554769575646, 0, 8011, 5, 7.8, 20, 0]
  - [81, 10, 2.17443935975899, 3.2030659359088487, 0, 8122, 8, 8.1, 20, 0]
  - [82, 10, 2.0864521080817027, 2.8752656800735035, 0, 8206, 8, 8.4, 20, 0]
  - [83, 10, 2.2002686198248, 3.083862236239086, 0, 8312, 7, 8.700000000000001, 20, 0]
  - [84, 10, 2.569810130845962, 3.0883431418809333, 0, 8403, 9, 9.000000000000002, 20, 0]
  - [85, 10, 1.9402241453550642, 2.7718631314818376, 0, 8500, 7, 9.300000000000002, 20, 0]
  - [86, 10, 2.064119506783037, 2.9892813030857255, 0, 8600, 5, 9.300000000000002, 20, 0]
  - [87, 10, 1.9042836701349282, 2.7426559755018607, 0, 8700, 3, 9.000000000000002, 20, 0]
  - [88, 10, 2.1748988670966427, 2.928814620205318, 0, 8800, 3, 8.700000000000001, 20, 0]
  - [89, 10, 2.16018954085615, 3.0440687293564914, 0, 8900, 3, 8.4, 20, 0]
  - [90, 10, 2.0406923785434006, 2.9763186029981705, 0, 9000, 4, 8.1, 20, 0]
  - [91, 10, 2.2318989590649454, 2.8328011227852548, 0, 9100, 4, 7.8, 20, 0]
  - [92, 10, 1.8155815876323993, 2.6409465955510267, 0, 9200, 4, 7.5, 20, 0]
  - [93, 10, 2.2063786050846117, 2.909473929304171, 0, 9300, 4, 7.2, 20, 0]
  - [94, 10, 2.24109356703895, 3.078768728435241, 0, 9400, 5, 7.2, 20, 0]
  - [95, 10, 2.1681207033045045, 3.0035350726137873, 0, 9500, 4, 6.9, 20, 0]
  - [96, 10, 2.1187611102035357, 2.8055085594293554, 0, 9600, 6, 7.2, 20, 0]
  - [97, 10, 2.183707799824181, 2.8072406906888583, 0, 9700, 5, 7.2, 20, 0]
  - [98, 10, 1.4452487054356524, 2.4717934173346667, 0, 9800, 6, 7.5, 20, 0]
  - [99, 10, 1.8419815271915114, 2.709857573660721, 0, 9900, 3, 7.2, 20, 0]
# checksum 89d98b3bb378d137
