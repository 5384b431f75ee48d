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

rng: 2352368029780833995 8876929801064409823 10435312930540184684 15596780041942232568 11179460420425221154 2573898242864882783 8245989820145480866 563649297205317282 856988497192718632 17549792483068501666 6174114806809318833 1440383187781332501 3656592972003353636 1975674767229551355 12875490658077556305 9754904294614002869 7058536693244805466 1303406383401793944 11486626927517153839 3677874381047524448 17150266557964451552 9890685313090268584 2798425544238615872 14094208174337043153 11225784106664926585 3588775984430101071 890969635528384946 6591086216454495009 12485320752244798813 7779987598827849108 6690469054599109580 3893413715455032433 2770831912546096256 8240933869149267323 154830153459441719 9130873980887652700 8058441623937711107 3256300523002264787 1612039248638588888 4460692054399957940 13800341224888324621 676588609914663331 8962290571707113618 6136681072126545343 967407401322934773 9266396818927830581 7442971044355191533 16813249371524363631 7553342989663266956 13008829120360768977 17496280680841757740 5362414500208429243 431980930445983505 2324147932541075298 17413582860285709151 3988306918878265305 15487893174486840832 10543527248800724046 15116100991447282634 5737335233634851943 6552152259656859882 152484332405624514 7537197452444138883 5598450039413267686 18275544108422669364 16973924838462878014 5441172286839905692 16152258920578933553 12054582692137379900 12800571138996106445 942711968998379997 5012182265945314603 10814723735534734354 3328533201152298781 4256581636254045115 17823973244433057079 10568132198777020668 11607361463416303149 15595799595823482423 5805592063888015512 6909722666192196038 6293187604343127147 18143039246169255843 3078994788746992372 17165561231864278788 2191606781078041066 6911557022935014792 15972813453587064394 9162721325485128657 13889178241601504791 13186241123888732757 1860711405742087458 10338972607638898122 57944626842796716 7939870217260106106 15823163296579823651 765655220782528879 12967814545026751896 13436122000804034608 5923614028457354706 5917255941092488333 9915896470131763724 17668700050458034979 18247706622353616759 348753840153259526 8394626910088930272 15241029594027781145 3371397021346887354 13506383014006214428 11984685582027535288 17716255729828622063 4790744158967768031 7275833170623139456 4955524666752124739 7869161850287007152 708554564253972077 5652117697093328596 8183173733539170843 12891018667130058412 2028400864204992510 6132105430518764633 11452283280382792741 4268458364125921756 5768616182093457739 11220421975898434331 3793354674540004437 1681901162622302889 2516177327576817271 4525455602512620343 15738867265428472296 8223506615519888735 13908844845058389762 9844662067139309823 1302569243527391409 3808376642034022309 17630755757107279820 16932313194410359541 9771864235472872041 11630051700913550325 4039042529558063742 14278701837967617701 9393687364014079067 13895662880949875508 14206500957387708140 13063401486661361423 4037956724610058234 4241078226936793110 15667668147464313034 7382758295183449549 15552860969044542721 7432487070670816861 3164545274411892524 3081028639819769813 3854570421458661969 7128263735566509225 5097079045628055332 5198154460126830516 6089652076591534610 48755415438393416 4318514771655571210 14230025321139842158 17617859946941084616 5917774389705187736 9980412201404101078 15207317464486187952 14600060372984469158 9687488450595127004 4787041271505795467 15148956121345467008 16353758064850445393 3015522587025553801 10015077304760548305 7758783639113413013 2951917961014668350 6857103189634919457 805989982511428382 2710029052913492838 11799078130217470755 6327035740463244802 17447058892356071010 14991539411834226126 9947642077434506809 2758670452325986960 14881014342103746949 7025383487832670175 6655834728560333062 12824138678070257475 17669559316019479037 12136963265895431195 18176357615730848108 2426816022380943419 11093523639267678626 16995868254023441597 8906943792169507841 16722145390498440953 7656070123098111746 5942909886712413517 12890226227908822356 16597099059390227694 6224715848556966755 11611598964796033877 12088058580848615078 13339077952223839562 1264667955668977653 5300718015164207319 8042941639965413564 5553928160545946442 12773211978697144660 11086779665379193316 1115947478879853264 8542146196985982959 7819407487211002165 14140069348634392657 15756687682342928398 8849912428863217131 16582934470828272150 16143162173300777723 2604421379552087679 3665000466044324641 5174693025419911542 17175697867131871297 13380208036123452665 6273139240091013530 11629440543688634969 9127496659059741072 15489768633318350420 2612628833250165971 13563513715586188111 2176724052192991301 18362746233474070510 1943345863166369949 11592269353003758241 5813874786757037371 227489009810044410 13251782278114149215 8296993820401006078 3527085755082984041 14401765552879290096 15812404520484211643 6311294918042679339 4894129358532823890 10082002461726192273 6012498267840255162 4653110662025255427 14899441642789291623 14392178139757694350 7741515531367781944 6856010603468204238 10551449207425136889 4742068919599660664 9920644601782457355 4726300961745531376 16082210941610937276 16919498411909313299 4193377828972624749 5535161954012945424 11181022422647304840 3938206025077139187 13854646984437367471 18234202785821290425 6571856722175189413 11464224684065667876 6779509244428074905 9837283601840352266 17434395740201417298 12048276449541484113 760101162563825629 11889563484989500336 512427031769327820 5771954646590557072 2627313146100292893 331514496267766603 5822026191070085580 11629692563463067308 876672258166178198 4227730375949572796 2706067154501537226 2644939469157599839 15233356948885447256 16942584556964813282 4634216490424686575 15985433927740771941 116789361676557066 2937640917316361690 13139357978813223252 9257834432079341761 4515223469403709783 12360759746989226277 1524274275342295834 8138543850599298643 11958211762507527000 16549486693702946724 11469091213731279912 15713200171753643408 4059929200351135619 5733713996344695246 7646619391750742440 12676503225903006200 1367993191834830191 14751072136215541511 5715459236075463946 15142140216962945385 11660409100652557782 7976717425941446657 17896952537559349792 6558286415493836559 16590839747064394312 1601311444802676706 14807699834838370704 13697871831813878999 2110519173138868269 13362171894876368296 91
next_genome_id: 10100
next_species_id: 12
threshold: 6
innovations:
  next_node: 14
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 11, 18], [1, 5, 1], [1, 6, 6], [1, 7, 10], [1, 8, 12], [2, 5, 2], [2, 6, 7], [2, 10, 16], [3, 5, 3], [3, 6, 8], [3, 12, 20], [4, 5, 4], [4, 6, 9], [4, 9, 14], [4, 13, 22], [7, 6, 11], [8, 5, 13], [9, 5, 15], [10, 6, 17], [11, 6, 19], [12, 5, 21], [13, 6, 23]]
  splits: [[0, 6, 11], [1, 5, 8], [1, 6, 7], [2, 6, 10], [3, 5, 12], [4, 5, 9], [4, 6, 13]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9224528776884633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6375973683163962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26064321029794485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8414239021082541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04734729720448888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2680184925097716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7935675534912356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39873161191377504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5472880825552932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7722562729603172, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8894498547986771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5264829263138764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2402117684670568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10603194769166358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7331385961828971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20099452247450722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.411110640959442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4124798142041555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1043270263342584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1287366588820547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13091934815620554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6941646675510713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.015486278642133644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0941291687657522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.07775746874643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1644886899663585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3520079041845403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2916876136449726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.46962670478304386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2321084089024228, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.101783519995859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24350597453061643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.20077592689139, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9104903822947148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1502669104807477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5264829263138764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13091934815620554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9072513234034869, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.015486278642133644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20083139664122837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0667402676722477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.185372283740629, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0124564375782632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9784762259888105, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1634982797920232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6648109546888334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2402117684670568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10603194769166358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11475897076265051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2808422698557819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35688008128868143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4945196287350728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.217731177115281, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11688356264817257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6648109546888334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2402117684670568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5040544250339317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7331385961828971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7309394253281285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8069886027567668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8802400662757607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5783056552060813, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1634982797920232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6648109546888334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2402117684670568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10603194769166358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7331385961828971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.048036257028325424, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706978953401866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4945196287350728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35204835805518464, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.49853208431536045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5391016700911195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2402117684670568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0442605513866883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11526357038368273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6129866645880331, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7564438373286757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.526968043997606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3930040741961796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.060740274010169, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.251937957545562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.656581218881136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0969006290968382, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0527570058661309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8878740118052397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7309394253281285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7883932120770383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8351333616320517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.060740274010169, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1634982797920232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4042225015989658, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2402117684670568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10603194769166358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.536256404655922, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2808422698557819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9310372880544817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.406142141013051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4945196287350728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2517451158581254, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1634982797920232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.656581218881136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4857067127095467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3729603466053396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11526357038368273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1827658659038778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8069886027567668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.5220992999284753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7628337755895246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.060740274010169, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4663396563157791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8806063070980366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.46962670478304386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1168794334205272, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5421631068872085, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23924966361223815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.945005471528568, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7753838261562718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1407917034859106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.196230836054527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9467813713432658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0442605513866883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8356666467332268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24350597453061643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1838819694374916, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.364932788963694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8020727893047944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2755552244884965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0365441325191573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35650480803394163, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8414239021082541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16595368655723325, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5801442036516887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7935675534912356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.633673706646462, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5313075270230725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5350760618736968, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3201046217622963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5264829263138764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23236949581138489, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5040544250339317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6118996709472229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20083139664122837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8351333616320517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1407917034859106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.447343592485354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03823232268163995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12445583877988878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.015486278642133644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20083139664122837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.364932788963694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4124798142041555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3140056645278777, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9600735733828953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.656581218881136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4857067127095467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5598554599109866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6118996709472229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3875666318427035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7176718544590764, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.686864678925012, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9104903822947148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.251937957545562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3808396862013401, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2402117684670568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15005990946809178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8356666467332268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24350597453061643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1838819694374916, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3329732156145804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8351333616320517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.060740274010169, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18438268016726567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2368552322194304, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0969006290968382, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5040544250339317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6118996709472229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.481002540911975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0099341335680934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8351333616320517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31239653386853117, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18029119921883796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.196230836054527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38110223024185147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4271564910410971, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26747594717450035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3125478976536584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09034844819120114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.798613695418163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0048827932818867, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35204835805518464, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7689946496072746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8806063070980366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.46962670478304386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2321084089024228, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.101783519995859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23924966361223815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.776630000522717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07676671144157265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24067533315262069, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6375973683163962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26064321029794485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8148344076592876, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04734729720448888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2808422698557819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0894612912229267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10621108214085284, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5968242470641563, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1407917034859106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5264829263138764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2402117684670568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0527570058661309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8126176640770334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20083139664122837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0099341335680934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.364932788963694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4124798142041555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.820955776258073, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.004047969591444128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5264829263138764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7743536320727777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2516203262518377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6446774110461846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20083139664122837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9324814256429032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.732568978310956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7808667880634663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3520079041845403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.656581218881136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.46962670478304386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9108172534111622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.101783519995859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23924966361223815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7874315812805104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.686864678925012, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3240976391214343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.060740274010169, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.021274761646641993, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5264829263138764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42411398236577225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10603194769166358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7331385961828971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3137963484262125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5326938339290607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1634982797920232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.652448540880005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3555915852820307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.364830660324464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6118996709472229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24350597453061643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8140818084999586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9104903822947148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.172270175270509, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21830625034059317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5264829263138764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03823232268163995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6941646675510713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0010429297527637191, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7333568418115602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6007362033516388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.364932788963694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7650205270524564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3334584525836973, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.196230836054527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19736933564019513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2220936182752955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9729226930720987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7309394253281285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1366609507763663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8351333616320517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5783056552060813, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1634982797920232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.656581218881136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3005922505493417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0442605513866883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42785742567324814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.432966531887043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0552226995436893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3930040741961796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09211735700005143, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1634982797920232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7623917829970301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29922561439186635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2220936182752955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43529039937832625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2808422698557819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5883028570649885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.07775746874643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.49546263886738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4594784788056223, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9049991710641955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6648109546888334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2402117684670568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10603194769166358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7331385961828971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24350597453061643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5883028570649885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9104903822947148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8783849947403448, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.378032456399479, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6648109546888334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0173238055446587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5092073296919546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21642376363375737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0095333308317702, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8552600363544174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.37526584449531075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.914993995380797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3832481745460662, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4594612315239492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6648109546888334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2402117684670568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10603194769166358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7331385961828971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3157304654586263, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5883028570649885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.07775746874643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8802400662757607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4826040191907217, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1634982797920232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5391016700911195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1923228914760287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5197283321518118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2157483463704162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24350597453061643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1838819694374916, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3329732156145804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8377042397824062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.060740274010169, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3334584525836973, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.196230836054527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15508048049186096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2900829706111376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9760586099051491, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7309394253281285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.49546263886738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5783056552060813, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1407917034859106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5264829263138764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03823232268163995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6941646675510713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.015486278642133644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20083139664122837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.364932788963694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4124798142041555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5554625484381439, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.326570686269132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0969006290968382, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27005299321325205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1043666519105544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23924966361223815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8069886027567668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45783914358695876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7722562729603172, enabled: false}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4449412522879864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.831230048918297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38110223024185147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09826150977582879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0687510567354113, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3218349392773048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18071819698187475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.798613695418163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4124798142041555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.021274761646641993, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.656581218881136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4857067127095467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8591730673035156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2654120416882228, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2808422698557819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6467844666794682, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.686864678925012, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2120925860565117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4111707990878033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6538741502732826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7624484282867976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8591730673035156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8878740118052397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2808422698557819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6467844666794682, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.843454328701556, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10621108214085284, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.060740274010169, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3520079041845403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3108846779187704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.30432220497521956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29316162206922236, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0986348378055055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0941291687657522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.07775746874643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9581269209210048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5741957227005724, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13186177610744665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.656581218881136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3005922505493417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34159061948362024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7947075088120467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4141672928209401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.602218754995179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7660039828996554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1051207445659244, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.021274761646641993, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.656581218881136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3005922505493417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8591730673035156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06274520023580443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23924966361223815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.242051204343025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9104903822947148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3337432464246214, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24067533315262069, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.656581218881136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.26304843197056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0527570058661309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5087397895183512, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2808422698557819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0099341335680934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.99871313571488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10621108214085284, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.060740274010169, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9184360637469804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9635972648169664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4857067127095467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8591730673035156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6118996709472229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.521221491103024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8069886027567668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.686864678925012, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0905303452303243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.060740274010169, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4461937788908361, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8806063070980366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4690080175614886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2321084089024228, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.101783519995859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23924966361223815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.686864678925012, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1722832890548907, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.366729614204367, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1634982797920232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6648109546888334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2402117684670568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10603194769166358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8544477000117577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2808422698557819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1838819694374916, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3329732156145804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4945196287350728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35204835805518464, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18029119921883796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6648109546888334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38110223024185147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3729603466053396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5402039951457409, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0941291687657522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07992080683826946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.07775746874643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8168144096661971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39236529592967473, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1407917034859106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.196230836054527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.590878841938937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12445583877988878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.015486278642133644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20083139664122837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2852186068091063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.364932788963694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2781655082915324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1407917034859106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5264829263138764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13091934815620554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6941646675510713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.015486278642133644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20083139664122837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.846772789776149, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4124798142041555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.021274761646641993, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.560008410984574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07505850536812808, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8591730673035156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9108843226737673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2808422698557819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6467844666794682, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.686864678925012, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9104903822947148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1407917034859106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3785496900835272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13091934815620554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05975600229737852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.015486278642133644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20083139664122837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5314873220146619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9606801063039205, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6641131277726733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7743536320727777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2516203262518377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6446774110461846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23924966361223815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8069886027567668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8351333616320517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23333390349423694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5264829263138764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.055806875325825844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9590248732673693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6446774110461846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.304927902531467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11619665607759189, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5014868507553567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3520079041845403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8806063070980366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.46962670478304386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2220936182752955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9760586099051491, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23924966361223815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7910844199993624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.686864678925012, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9644067847897951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9224528776884633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.656581218881136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2994196401892779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5040544250339317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6118996709472229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2680184925097716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5395500259168651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8351333616320517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7722562729603172, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1407917034859106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.238162376979849, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46319055156890354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.028103923668929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.813879803765413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3218349392773048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.364932788963694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7628337755895246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.057473513648922406, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5366597144931806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3958740173774835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0969006290968382, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08330531127481594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4865118295497821, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34491377338406654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22278983681573594, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.131798552222985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5313075270230725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5705522516716544, enabled: false}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4609755283074154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5264829263138764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03823232268163995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6941646675510713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24081879093036312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20083139664122837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.364932788963694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4124798142041555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.021274761646641993, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.549130888451774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2402117684670568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2870730290030498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9529295532352007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20099452247450722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.686864678925012, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3499477353407765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1407917034859106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5264829263138764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0173238055446587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9209199738754087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11230190515488973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20083139664122837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.07775746874643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4124798142041555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9219383893028792, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9224528776884633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33653966620450326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26064321029794485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4709444446280968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04734729720448888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2680184925097716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7935675534912356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3412970213012625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5472880825552932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7722562729603172, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1634982797920232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6648109546888334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20573684235649425, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10603194769166358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7331385961828971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2808422698557819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9773751525696633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.37440301018752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4945196287350728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35204835805518464, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1407917034859106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.196230836054527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38110223024185147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5649071848347993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.015486278642133644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20083139664122837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1459207577024453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.095191143579319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.958296915460185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36846571655958593, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3334584525836973, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8806063070980366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.055806875325825844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2220936182752955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9760586099051491, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23924966361223815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.686864678925012, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34704110015791534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6047727637243335, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1634982797920232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.656581218881136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4857067127095467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8591730673035156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6118996709472229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24350597453061643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8069886027567668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9104903822947148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14701708530926605, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1634982797920232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9263816211542626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4857067127095467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4510840261716123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6118996709472229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2808422698557819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9310372880544817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4945196287350728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35204835805518464, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5814940149589622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6648109546888334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0173238055446587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.075418618817779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22251598334275485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4189065831193296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.242174620158094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.07775746874643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.155941662227584, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4826040191907217, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6578350838163625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8505858628866259, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9449270076842318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10603194769166358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6118996709472229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2808422698557819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3604341699473983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.686864678925012, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4945196287350728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35204835805518464, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6332109871209772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6648109546888334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4181041918222747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10603194769166358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7331385961828971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2808422698557819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5293336320094506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.713843556901053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7745550794370077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3271056723375663, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3270655806220246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7791329683955002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38110223024185147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12445583877988878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.015486278642133644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24350597453061643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1838819694374916, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.364932788963694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3930040741961796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.060740274010169, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23333390349423694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5264829263138764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.061859782748733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2516203262518377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11526357038368273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35509883962088906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4402880851170194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4586843399824601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.057473513648922406, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7203485179857505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.196230836054527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38110223024185147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.052380378610971, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04133517988625146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20099452247450722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.524019385924455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.633673706646462, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5313075270230725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2036570667732325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.196230836054527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38110223024185147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46640644835740963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0705472983155873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6759810034351352, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7062078281630149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9380369680226064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5313075270230725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3271056723375663, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13186177610744665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.656581218881136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0969006290968382, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5040544250339317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06274520023580443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3844649558836268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0552226995436893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7369561984204449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0887529678933787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5783056552060813, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9327283071729355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5264829263138764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2402117684670568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10603194769166358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.431608300888049, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20099452247450722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4124798142041555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9224528776884633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6375973683163962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2402117684670568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7216633849313068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8356666467332268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6349155552623372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1838819694374916, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.698748225607643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4052257928329174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7885396941601792, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23333390349423694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.550575854948968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7743536320727777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2516203262518377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.016825657261458238, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.025467713946927317, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9324814256429032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4124798142041555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.251937957545562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.656581218881136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0969006290968382, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5040544250339317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06274520023580443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7309394253281285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0552226995436893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8654531811031876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09211735700005143, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1407917034859106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6640951645548991, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38110223024185147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12445583877988878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29329211902050834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4159691418957997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8621777700897812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.364932788963694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.958296915460185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9973561257014777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2287261701578163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4857067127095467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5232595916801852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6118996709472229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24350597453061643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.587709143910879, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.582641777910111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8168144096661971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.014276549064486, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3334584525836973, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6648109546888334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0737056578599584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10603194769166358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2693147072739315, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2808422698557819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9417783439330034, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1607036770549648, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1407917034859106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1690703165315903, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27616099218369855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12445583877988878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.015486278642133644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20083139664122837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1459207577024453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.364932788963694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.958296915460185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2307204920549812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.656581218881136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16746171408946625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8923796245743824, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6118996709472229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24350597453061643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8069886027567668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.364932788963694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9104903822947148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.060740274010169, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3334584525836973, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.196230836054527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.055806875325825844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2220936182752955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7698724095524404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.304927902531467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.07775746874643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3553312171730143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6829480241315216, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9224528776884633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.339680719570017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26064321029794485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0527570058661309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04734729720448888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4223312703754879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20863408800890293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39873161191377504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5472880825552932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0838817211323708, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1634982797920232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1244284389501882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4857067127095467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10603194769166358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3949417599042605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20099452247450722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8069886027567668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.480320711338136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5218115223959736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1407917034859106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.196230836054527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5461077876589409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12445583877988878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22595670067279341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20083139664122837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7966513426220077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.364932788963694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1451800142268225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.005252215831261493, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5337710736828873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6648109546888334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2402117684670568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10603194769166358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7331385961828971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2808422698557819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5883028570649885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8168144096661971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18921336369458397, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1407917034859106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5264829263138764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03823232268163995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5040544250339317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5723090995059621, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20083139664122837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8298341840873142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.364932788963694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8351333616320517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5783056552060813, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1407917034859106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1685436047928937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03823232268163995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6941646675510713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8571541356480892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20083139664122837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2573776657186365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.181596954471704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4124798142041555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22908125113111621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8806063070980366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5288598538485362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10603194769166358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02239931285368857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2808422698557819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9639294848287263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.686864678925012, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.07346973055643, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3520079041845403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.191364956255247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.46962670478304386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2321084089024228, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4443061342279685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23924966361223815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.432255429589968, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0905303452303243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3637934844411731, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9863707482447632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.656581218881136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2599672079980229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0527570058661309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6118996709472229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3958659074255752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3444204601525183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10621108214085284, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.060740274010169, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3520079041845403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8806063070980366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.46962670478304386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4520586224271709, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.101783519995859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23924966361223815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.686864678925012, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4473439054987018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007413975132183642, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1634982797920232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6648109546888334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2402117684670568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34159061948362024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7331385961828971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2808422698557819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0552226995436893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1403221678301203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09211735700005143, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9224528776884633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6375973683163962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26186432022693357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8414239021082541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20090122982941805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11355311924056935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8443750812620376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.031891253022269084, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8351333616320517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7722562729603172, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3334584525836973, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5264829263138764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.055806875325825844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08681072167484416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2451838287479562, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0778056306689458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720525200391631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.07775746874643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4124798142041555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8745029176889161, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 5
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9967
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0069700102540828, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.3935670223688863, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2402117684670568, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0442605513866883, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.1855842910505029, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5366830514842704, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.8069886027567668, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -4.346087217659317, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.3930040741961796, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2845991579126284, enabled: true}
  - id: 11
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10033]
    representative:
      id: 10033
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.378032456399479, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.6648109546888334, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.0173238055446587, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.5092073296919546, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.21642376363375737, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0095333308317702, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8552600363544174, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.37526584449531075, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.914993995380797, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3832481745460662, enabled: true}
champion:
  fitness: 10
  generation: 5
  genome:
    id: 512
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9906908328999202, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6653119457902572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06667199891234166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3982820024606255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6629555974498382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44539498812584133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12813019285684302, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6414224212192776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6383964324609978, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7722562729603172, enabled: true}
history:
  - [0, 0.6878651484958556, 0.0068786514849585555, 0.06844171811768554, 0, 66, 1, 6, 10, 0]
  - [1, 5.710736051826758, 0.23169011596045383, 0.9483556925761042, 0, 173, 1, 6, 10, 0]
  - [2, 6.33026139891663, 0.5990820877730034, 1.352731099281313, 0, 203, 1, 6, 10, 0]
  - [3, 8.807921363442777, 1.1466437567787304, 1.8311032026484022, 0, 304, 1, 6, 10, 0]
  - [4, 8.807921363442777, 1.2872256339478005, 1.9180974579771108, 0, 400, 1, 6, 10, 0]
  - [5, 10, 1.6068009856407206, 2.376567388779178, 0, 512, 2, 6, 10, 0]
  - [6, 10, 1.3639543835507604, 1.9480907011697854, 0, 600, 1, 6, 10, 0]
  - [7, 10, 1.8226052422513315, 2.3568048419949434, 0, 700, 1, 6, 10.01, 0.01]
  - [8, 10, 1.824439349507206, 2.3513180751514096, 0, 800, 1, 6, 10.06, 0.08]
  - [9, 10, 2.1825706540864247, 2.6366272959533967, 0, 900, 2, 6, 10.06, 0.11]
  - [10, 10, 2.1702600552879887, 2.7342762797246682, 0, 1000, 2, 6, 9.95, 0.06]
  - [11, 10, 1.8322305732382693, 2.351740570913818, 0, 1100, 2, 6, 9.73, 0]
  - [12, 10, 2.5434500106295963, 2.956064521674342, 0, 1200, 1, 6, 9.88, 0]
  - [13, 10, 2.6990464434897374, 3.0247016002155114, 0, 1300, 1, 6, 9.93, 0]
  - [14, 10, 2.7405816374733716, 3.070160591020094, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 1.9293196331970728, 2.407539131470154, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 2.359268234250624, 2.7420136733489393, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 2.004381559462585, 2.412294171823552, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 2.310007160144869, 2.571254606971353, 0, 1800, 2, 6, 10, 0]
  - [19, 10, 3.126834586391859, 3.112771595834302, 0, 1900, 2, 6, 10.01, 0.01]
  - [20, 10, 2.5558474305005223, 3.3944711176898936, 0, 2000, 2, 6, 10, 0]
  - [21, 10, 2.118443170445706, 3.0381682410691555, 0, 2100, 2, 6, 10, 0]
  - [22, 10, 2.3902075770368545, 3.0316269025017633, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 2.2571637986537025, 2.881910212239968, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 2.0234711045486438, 2.7049896314747097, 0, 2400, 1, 6, 10, 0]
  - [25, 10, 2.756506573184637, 3.0618597640564853, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 2.4715665437149696, 3.1315718627866804, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 2.0469207366775306, 2.6434185075677985, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 2.308884603460753, 3.1653146994405943, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 2.9885269275200717, 3.0499045110222096, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 2.7343216046237866, 3.06039824202155, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 2.9529654925902293, 3.2354860770130927, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 2.366289843995675, 3.1019531598078967, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 2.272514130785506, 2.7954286296632547, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 2.408963336696389, 2.878830409073562, 0, 3400, 3, 6, 10, 0]
  - [35, 10, 2.4802572139081835, 2.989137688306329, 0, 3500, 1, 6, 10, 0]
  - [36, 10, 2.450677721298901, 2.952866246888089, 0, 3600, 2, 6, 10, 0]
  - [37, 10, 2.445774807728551, 3.032083063557403, 0, 3700, 1, 6, 10, 0]
  - [38, 10, 2.2730929615085675, 2.983735101946467, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 2.162340888466051, 3.1306831068493564, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 2.6568724721945087, 3.19022247550736, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 2.4009816569081246, 2.9205043975113396, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 2.7407706891205335, 3.230016291393724, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 2.432973735332867, 3.2135675704993356, 0, 4300, 1, 6, 10.01, 0.01]
  - [44, 10, 2.770881067585291, 3.319521866843536, 0, 4400, 1, 6, 10, 0]
  - [45, 10, 3.202541077511031, 3.4489123603030976, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 2.98489877008881, 3.2913330883585092, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 2.815231521806737, 3.2505403944948617, 0, 4700, 1, 6, 10.01, 0.01]
  - [48, 10, 2.5299339123193025, 3.2098164757571994, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 2.56833381431681, 3.140589819693676, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 2.884359895549766, 3.2205205593891653, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 2.8335902367118218, 3.36603290456514, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 2.5158839807612305, 3.2062226045316935, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 2.7675473495721667, 3.2028912605166706, 0, 5300, 2, 6, 10, 0]
  - [54, 10, 2.80305815007271, 2.8637513100814456, 0, 5400, 1, 6, 10, 0]
  - [55, 10, 2.51782177408339, 2.9677036882468486, 0, 5500, 1, 6, 10.01, 0.01]
  - [56, 10, 1.966898069910601, 2.4733478934913165, 0, 5600, 2, 6, 10, 0]
  - [57, 10, 2.011592236665115, 2.393670520736127, 0, 5700, 1, 6, 10.01, 0.01]
  - [58, 10, 1.5591865394701834, 1.9392417823283408, 0, 5800, 2, 6, 10, 0]
  - [59, 10, 2.395795852561348, 2.7126668896734327, 0, 5900, 3, 6, 10, 0]
  - [60, 10, 3.9331530886358372, 3.7610897216648427, 0, 6032, 1, 6, 10, 0]
  - [61, 10, 3.0912181291849845, 3.576573644710581, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 3.1929540295837597, 3.7566202165106026, 0, 6200, 1, 6, 10, 0]
  - [63, 10, 3.405066250413256, 3.6685052024438702, 0, 6300, 1, 6, 10, 0]
  - [64, 10, 2.980087069673688, 3.182011098687417, 0, 6400, 1, 6, 10, 0]
  - [65, 10, 2.9532188975413316, 3.2160484588736318, 0, 6500, 1, 6, 10, 0]
  - [66, 10, 2.720745284255851, 3.3439591552806154, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 3.1362138372159536, 3.717534220700534, 0, 6700, 1, 6, 10, 0]
  - [68, 10, 2.65494945239828, 3.2001861134290737, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 1.7631693761939942, 2.4475441009658296, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 2.1840978118089565, 2.61807426100856, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 1.855412682182394, 2.752442530490188, 0, 7100, 1, 6, 10, 0]
  - [72, 10, 2.5653728044542015, 3.4157321089668087, 0, 7200, 1, 6, 10, 0]
  - [73, 10, 2.7177764214935287, 3.110664352155575, 0, 7300, 1, 6, 10, 0]
  - [74, 10, 1.939206343329986, 2.7680590621262358, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 2.5313297205666134, 3.189324919229652, 0, 7500, 1, 6, 10, 0]
  - [76, 10, 2.314306851714443, 2.9456662568775833, 0, 7600, 1, 6, 10, 0]
  - [77, 10, 2.581855657426751, 2.940665939902864, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 2.4529981750900545, 3.1263319340018345, 0, 7800, 1, 6, 10, 0]
  - [79, 10, 2.115671876478441, 2.8696729752979393, 0, 7900, 1, 6, 10.01, 0.01]
  - [80, 10, 2.37799149217107, 2.7381686499971636, 0, 8000, 1, 6, 10, 0]
  - [81, 10, 2.3013433018553133, 2.7901590665074454, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 2.169147561818676, 2.812608138980969, 0, 8200, 1, 6, 10, 0]
  - [83, 10, 2.285621203957226, 2.7533757500602127, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 2.428372215097704, 2.883667520130303, 0, 8400, 1, 6, 10, 0]
  - [85, 10, 2.855820570448092, 3.158810631379722, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 2.3847797822953565, 3.020396991166797, 0, 8600, 1, 6, 10, 0]
  - [87, 10, 2.2873195039194574, 3.049543830304928, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 2.8834752218759614, 3.0775972884611336, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 2.7099085617574574, 3.3120368409496583, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 2.9062207501375097, 3.3062295898544307, 0, 9000, 1, 6, 10.01, 0.01]
  - [91, 10, 2.443341240619734, 3.0843913551610025, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 2.3981146959425446, 3.3398215462236656, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 2.330970279198288, 3.08712909785173, 0, 9300, 1, 6, 10, 0]
  - [94, 10, 2.2099705722694227, 3.200714951756877, 0, 9400, 1, 6, 10.01, 0.01]
  - [95, 10, 3.3769537853406786, 3.638501714889335, 0, 9500, 1, 6, 9.99, 0.02]
  - [96, 10, 3.0104134264719744, 3.758552934685996, 0, 9600, 1, 6, 9.91, 0.02]
  - [97, 10, 3.304684873917383, 4.015901962893125, 0, 9700, 1, 6, 9.89, 0.04]
  - [98, 10, 3.323063032729077, 3.821640886106088, 0, 9800, 1, 6, 9.95, 0]
  - [99, 10, 4.217269033392503, 4.133495993800932, 0, 9900, 1, 6, 9.92, 0]
# checksum 532283f6bf34b92c
