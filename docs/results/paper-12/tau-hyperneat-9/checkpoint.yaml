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

rng: 18059196285883711651 18057026184209422757 3563865021671133141 4473238673545024902 6400114074015783117 280628231640056909 16903905557920963265 6625091225322879503 14592802065523869516 1623232192214299430 377051253877822667 5726132058113814174 9742131522258434784 18394188827997138505 5270074805526016135 8179360578593102308 14445638545240169841 9336701719714564409 548649108199592433 14369374393746689912 1919415381052349930 3181853863622313442 17188430660860402640 16814355955808272356 2445832344492305439 12208051621632816541 13158649839761161572 12249380367420762469 7741024569252051533 5667116200733443368 3053340130239358169 7329352749507655498 9799406879714580342 14841103066809785010 1030236412427651454 1124692067991025516 11068323592135552250 5342412486845487531 10471592825452046220 10238133913319942758 11246152283298377369 7926060847367734524 13171733280372369286 16438904925596666978 11990821368811172917 1026091879914051192 12718139056464301743 2646960802518423483 4404978914911966789 13069224085804184106 243707625062175209 6464030263359241486 2615493565780698147 10474183094995542624 3197428021413288321 9512854559020964955 5685978784387661224 11681435115613690465 6969480855521596737 16627916066956852134 875325166115988550 8088295182980606550 15993014479064941693 11307065030516925252 10706741037142600122 10243111682105336022 14051661483757169362 5246165058690094135 1976085126156257354 9206085958825295429 9209152420369437804 6570430112825334996 7879853632719858327 13365864186980395251 16309798761539888031 12311976928032443076 9944440407517680949 3248950570925593248 5844932414206030485 9630954179411434552 616829362590731387 8676758621116203746 9343553648819547897 10557823763269744583 15020773232689294457 1258291567066544386 8222108410304564739 415837844680666602 13237718303038495691 11447588839097010542 15577744031573578062 17159413701716321184 12636534851861869615 12873584178008128850 892731802748385852 14780107643259940328 13051976125051652447 12064188654356277154 202741570986853159 13314092684538335128 599172679753316223 11694157852285478983 307473440880929504 3695806688915143123 609777753784143481 689764668873041146 9259404026137819147 10089337782059289620 3532613053110399528 11131132127471592574 9788947428373696093 7712711655772470025 900962773637197919 8326934317883934384 12694702671300605456 14934909975911452883 2396192271073960361 7874490789202881628 8073582308721542936 15976363066664385594 740554117469714849 896463736032055744 6566961817718426746 1697320539939177545 4817314317086466744 4074529307755313503 5679270063687094938 13361164571533649767 17338496629249193325 2596018335312717861 10692202916895403836 755283559503414511 13052211895669842778 12041684029535913437 16297754098415762766 4240109729247460549 13333325876048176016 4343897517106636525 15854949842770366637 1677625982317524030 2340610000271426155 12999350012068807331 10187146274905159732 16090240894731518718 7000194121098708959 889746019301065229 7084465664857624806 2174025583587053799 9633540645920354335 2091139720020242131 11030976142925094926 10943069690775478635 8629630323099088801 14396859293975166701 7242296505566904549 14336778038947858416 2913789876187024672 16010687683603104124 989051481673877452 12081542471206772482 13319387353063573344 12160976746699995595 11468832426889131259 4250630833686114313 620709879947560778 6426353319297553393 5288071656856801671 6986816820768511699 4371533846784052415 13874884245359534193 14604677099694703468 17135119344708178811 13454432362140360711 2246029283466841118 15225353144996645326 5189454537284307966 3965749073543167725 1577984524278247097 8230075582648241326 11268669765400973749 14665439650962728368 18225661013771885915 8277266891697669959 15755159590450252650 10361758604984110655 17067866534513967738 10003736934732903900 12168810353638549673 2468971866588204117 14904720881501803874 11231698693632151617 10553475500579596158 6913432740017130613 3183199402783248921 13453922006584453944 4369666084016379262 17751227229735495980 16356282902790292553 412753566390168908 15299965905159007367 14457088088581847354 5481956570278425144 7613207094206193589 15287689609054297161 17429487516935283963 4746359534791888325 16506723293166061204 9534744527976838151 14002964009003831749 11169727785761150384 2922437601210876728 13850212883243272167 17774698637703338047 13360653986436645176 5279531361780780544 14375343958133891361 1085608156786310866 8665571740824039387 3140489797308870918 545172925500764684 6124801234821897359 66651022689943745 10630780540476563758 2590621628657852945 15015029997080279095 18167969709091310736 10150825436198211287 18201651288862089805 4964421933115726119 7883046705021169429 7241999580188399887 13488987139877115111 6269377840279853335 1586111592893218078 10428877279058951020 12533654955594571527 10676683878681423863 7289065031226682418 5523121760363009400 7668119205141916679 15438521114260222021 3230430258819743840 17596352741936324768 13496058583787703675 3295023748038202700 2040881160257844468 8329445796504439276 12149178873166743604 10515103181094167770 907690986898783463 6714694830240624312 1933389772961026586 17928760234740635915 5059053388609386160 15789864543849883671 11793976976524206943 18343358660199986200 441595003304805718 9735325787109599953 6153259825421412022 13354822716677087019 17966497938080718978 16808087358763276148 3887578755264391096 17111557537693048036 7203976211215415629 8074478220704256998 9936490853025626366 9509761349490456604 16143247615881667788 1457557896262050041 13830992878339735071 5131937277232237035 8473647851041041456 15722821169156308499 2562646137674378254 13017274298035937403 4685109794743805253 1871404099915400370 16461062543240635812 1007395459976537679 5129735569417263290 1680327318721550858 12290800162844268535 9605051422450723066 12675717031232892329 86895445567657844 4392801781142080875 3799611073896541868 11221524177993475551 14055955341997628541 18125387781476102858 2432556583945440903 1717533848317359588 10385563774373211944 8215920605718371798 9017279305130616829 13147824117297543728 15036133176312376682 13089936756900416712 11705959255130678698 18241772951161171053 12358589538006299617 9237708684222206477 15214871984952249546 4651440835574676248 13025077803872143438 9567765009593963497 4003370304641808074 22187657706987835 2358648338450107509 2738448466692693576 160
next_genome_id: 10100
next_species_id: 140
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [1, 12, 26], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 10, 22], [3, 14, 30], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 13, 28], [9, 6, 21], [10, 5, 23], [11, 8, 25], [12, 7, 27], [13, 8, 29], [14, 6, 31]]
  splits: [[1, 7, 12], [1, 8, 11], [3, 5, 10], [3, 6, 14], [4, 6, 9], [4, 8, 13]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.258794796402959, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8987856499836717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6771551406947574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6223608080436633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20979726067763832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3018157641878567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2918328089412032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5852824607969958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4827991200937534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37378977891773285, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8706390505460688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0305531436680573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3317032378886809, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4245346820637368, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0630271719071929, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14648681930633106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7687804532010234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7131076950742756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.12094053790588, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4822059859652785, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.258794796402959, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8987856499836717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.41835543882986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6109543979632996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.788102527906337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3018157641878567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.781230251070109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5852824607969958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3534741492720506, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7055216176831749, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8706390505460688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0305531436680573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3317032378886809, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3747244817471027, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0630271719071929, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14648681930633106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7687804532010234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7131076950742756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.452779003117391, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9824307788994516, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.258794796402959, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8987856499836717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.733257975595554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6223608080436633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20979726067763832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0636637901727018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2918328089412032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3612874577577886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4827991200937534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15159024353183032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1222023874817264, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1946582826890884, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8783419512682815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3747244817471027, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0630271719071929, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14648681930633106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7687804532010234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3818063032804292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.4496754353917614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5326949026151926, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.258794796402959, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8987856499836717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.555940447444848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6223608080436633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7883178816016352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3018157641878567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0523575134025562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3771244831808358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3153350616270678, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15159024353183032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8706390505460688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5816805307141933, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5253701477914392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.19272861202716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3194996280017024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14648681930633106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7687804532010234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7131076950742756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.4496754353917614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5326949026151926, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.258794796402959, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8987856499836717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6701336316915738, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4993473029090748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4877847742118697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3018157641878567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.781230251070109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3771244831808358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4827991200937534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7615441670501517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6108118291117903, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1946582826890884, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3908819419016042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5574220773504415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0630271719071929, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14648681930633106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7687804532010234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7131076950742756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.573464534810208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5326949026151926, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.258794796402959, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8920223440753665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9910523962021014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6223608080436633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.788102527906337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6339602995098288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.781230251070109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.677345948452776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31879355606319354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21881523241284934, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8706390505460688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5264560553869646, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03813878862996828, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3747244817471027, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0630271719071929, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14648681930633106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4798881070487396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.762438472737033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.4496754353917614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.332031244434825, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.258794796402959, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8987856499836717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3724901214259735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6223608080436633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.788102527906337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25950139642784403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.781230251070109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5852824607969958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4827991200937534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0631468012255816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8706390505460688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0305531436680573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0149154320282755, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3747244817471027, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6150946329163267, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14648681930633106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7687804532010234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7131076950742756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.12094053790588, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5326949026151926, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.258794796402959, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8987856499836717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.60134277178926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5471731695185803, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.788102527906337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3018157641878567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.781230251070109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3771244831808358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4827991200937534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15159024353183032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8706390505460688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1946582826890884, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21513452765404717, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3747244817471027, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6270596134975701, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14648681930633106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8427304493819653, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5549288847097145, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.4496754353917614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8431243377343418, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2226294977027123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8987856499836717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6771551406947574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6223608080436633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20979726067763832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3018157641878567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2918328089412032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5852824607969958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1959645392663327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37378977891773285, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8706390505460688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0305531436680573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3317032378886809, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4245346820637368, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0630271719071929, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14648681930633106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7687804532010234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7131076950742756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.836295670296723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3836692466608826, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6359581560585954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1564669171519537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.717871897375247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3266437242540109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5199399371082207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2365556116560006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8033714723518797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4991102903908071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9219244571719059, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42226158219537735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0297866877456876, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6840250673536687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0724968774238217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.103572909959928, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34067219719159936, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9570060514751875, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3983691138620561, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4004241429498572, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2699436185129271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2136956229758017, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6359581560585954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6788893057950445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0014204850440818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5627963344931568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15421945080463445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03827742186047711, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6735960225528368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23192306730248988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9219244571719059, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38161373995592557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22382914628642303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5239566915937637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0724968774238217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.103572909959928, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34067219719159936, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1130509077230197, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.007428684996262036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4004241429498572, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2699436185129271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8430934217917686, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.750404919350079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6788893057950445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0014204850440818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3266437242540109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15421945080463445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6743833369383927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5950611265831487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07438493370106586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9219244571719059, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3198943086842531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8832352256352357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2770964070098367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0724968774238217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.039162266550304, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4925202976302109, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8053719282485892, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4752565013737513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5893085605088395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2549264632254973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8898961784894805, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.750404919350079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6788893057950445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0014204850440818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3266437242540109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23762353001935466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26959810032290976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.19922540227248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25060576684503727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8219040038013286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7759856332203877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22382914628642303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6978749146535602, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0724968774238217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.798819283637094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12513302069792337, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8053719282485892, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8313812116390364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9464551303535265, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2577992007379808, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.333185615282256, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5413719332260958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6788893057950445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.374502742555676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.044938852964427345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23762353001935466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.620266215528402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3840564206414245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20249795415435573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.026046806227677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4037160773813455, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9601260795350615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6978749146535602, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5426993128438875, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0771839837753756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34067219719159936, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.209241891023842, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.007428684996262036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8154258674568395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.401903754573917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22115389315342357, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.750404919350079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6788893057950445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.135918523303645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3266437242540109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23762353001935466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.620266215528402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8033714723518797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20249795415435573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8211577532350081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4106507316550112, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7696859688600852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6978749146535602, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5426993128438875, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.103572909959928, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34067219719159936, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.209241891023842, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.007428684996262036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3738753371858974, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2699436185129271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22115389315342357, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4207609864310213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6788893057950445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.558535918144562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.044938852964427345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23762353001935466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.620266215528402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.942049246810236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20249795415435573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8219040038013286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4106507316550112, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.6945988629100452, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6978749146535602, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5426993128438875, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0219606785842315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34067219719159936, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2286583613398547, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.007428684996262036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.946727205149642, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.401903754573917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27570983790360415, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9182267510392834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6788893057950445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0464223926432723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.044938852964427345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5151744560733929, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.620266215528402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.19922540227248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20249795415435573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8219040038013286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4106507316550112, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.6945988629100452, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22982116403368114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5426993128438875, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0219606785842315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34067219719159936, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.209241891023842, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20273404537668466, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.798569174771829, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7501762345102626, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22115389315342357, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9003473198150436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9321964632900785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1402650719652125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6473978422554503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15421945080463445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6743833369383927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7665158360932824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25060576684503727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4690302882129576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38161373995592557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5365734825097452, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.45532930809146044, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0724968774238217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.103572909959928, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8862762551339576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20391416853983535, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.007428684996262036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4004241429498572, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2549264632254973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8898961784894805, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.750404919350079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06553924692349611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.223207138134866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3266437242540109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23762353001935466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8347279410777717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6735960225528368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25060576684503727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8219040038013286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3220312228743163, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0668408518527492, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6978749146535602, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.7932043127825996, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.103572909959928, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0476376144565518, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8053719282485892, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.007428684996262036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8547883728407075, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.401903754573917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8898961784894805, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.248120848960872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6788893057950445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.374502742555676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3266437242540109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23762353001935466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.620266215528402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6735960225528368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25060576684503727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9219244571719059, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38161373995592557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.6945988629100452, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2770964070098367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5426993128438875, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.122423280262126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.552118433375739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.209241891023842, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.007428684996262036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0476449918519894, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.401903754573917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8898961784894805, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0514127508073865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1564669171519537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.770735412643028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3266437242540109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5199399371082207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2685724515815306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8033714723518797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4991102903908071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9219244571719059, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42226158219537735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.0068912475644325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7727741631122982, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0724968774238217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.103572909959928, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7137603941586876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9570060514751875, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.007428684996262036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.004985385520203556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2708654340396597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2136956229758017, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9962334617082473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9882204574705354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.545458909533874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.308071179500698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0891516290825296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2648399230537134, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4580129288779142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.694073125699739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0570409434633756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3160537380662858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15609461918380263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.19678060727856322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0712730119713005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.111223116162651, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6170452235749604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0173249061927463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0216529803039434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.500444653453124, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6609140504054423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12559024191383622, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5228645118474936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9882204574705354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5130689742070733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.308071179500698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9765494495382574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2648399230537134, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4580129288779142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.694073125699739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0570409434633756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6989699048583603, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.33026898121840875, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4180200472007984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0712730119713005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.111223116162651, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4244780747256751, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0173249061927463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.210805371047236, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.500444653453124, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6609140504054423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12559024191383622, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9962334617082473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0373210200099154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0234888996949354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7470711416465956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0891516290825296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2648399230537134, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8449610410693424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.694073125699739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7483692661962151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7682872548701865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2536935635572076, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2603215376185354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.291928200443455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.111223116162651, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6170452235749604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2226289628595057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0216529803039434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.500444653453124, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6609140504054423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0572778224692378, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9962334617082473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0373210200099154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5948190633995671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.308071179500698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6766079101005404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2648399230537134, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8449610410693424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.694073125699739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7483692661962151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5392634808307699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6803014497970442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2603215376185354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0712730119713005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.111223116162651, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6170452235749604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2226289628595057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.171748902377681, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.500444653453124, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.455274051011892, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12559024191383622, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9962334617082473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9882204574705354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.545458909533874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0413725212846647, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4722356710163587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04260709190996051, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4580129288779142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.694073125699739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0570409434633756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3160537380662858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15609461918380263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.52789475604226, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0712730119713005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.111223116162651, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.145017297610959, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0173249061927463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0216529803039434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.880795736687264, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.029040413480352023, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12559024191383622, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2774944796171266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9882204574705354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4485496675152507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.308071179500698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0891516290825296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.062497171550494446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4580129288779142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.694073125699739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9275707901536181, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3160537380662858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15609461918380263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.19678060727856322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.867231224100003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.111223116162651, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.771241200142307, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0578805001000433, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0216529803039434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.850705596869309, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6609140504054423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12559024191383622, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2774944796171266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6858401113600006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3943162183045599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.308071179500698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7760553180308166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3542883823571196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4580129288779142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.694073125699739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20494019433872324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36814888695540354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15609461918380263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.19678060727856322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0096248338864922, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.111223116162651, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6170452235749604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9113389423585238, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0216529803039434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.500444653453124, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6609140504054423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12559024191383622, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06866070770758737, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9882204574705354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.545458909533874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.308071179500698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0891516290825296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2648399230537134, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4580129288779142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.694073125699739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.053498455350607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3160537380662858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.047201611710530056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6484607983627444, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0712730119713005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.155776904015205, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5645486406877996, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0173249061927463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0216529803039434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.500444653453124, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6609140504054423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12559024191383622, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8353961482945647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9882204574705354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.950301420524813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7847914026152161, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0891516290825296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12189652046702767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4580129288779142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.694073125699739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6364013061629028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3160537380662858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15609461918380263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.19678060727856322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0712730119713005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.111223116162651, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6170452235749604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0173249061927463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7438050847916036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.500444653453124, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13913594485519953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3757653770736957, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9962334617082473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4828684492361934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.545458909533874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3324957927553247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0891516290825296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2648399230537134, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4785109984320137, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.694073125699739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0570409434633756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1333489985718603, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.603623643494694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.19678060727856322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0712730119713005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.111223116162651, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.722612658665328, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0626094007069105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0216529803039434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.500444653453124, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.029040413480352023, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12559024191383622, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9962334617082473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9882204574705354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8895066125903036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.308071179500698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0891516290825296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12189652046702767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4580129288779142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.694073125699739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5137520715311911, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3160537380662858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3349380874924403, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.19678060727856322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7699741456070406, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.111223116162651, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.245530166410161, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5887051856348355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.878121752037378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.880795736687264, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7158354380300916, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12559024191383622, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2774944796171266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9882204574705354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2703121615493955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.308071179500698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0891516290825296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10103701737298837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4580129288779142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.694073125699739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.044170316730982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11897316866655366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.035440991851617976, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42307008480629316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3897748902756393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.111223116162651, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6170452235749604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0173249061927463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0216529803039434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.500444653453124, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6609140504054423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12559024191383622, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9962334617082473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9882204574705354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.545458909533874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.308071179500698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3842967415297809, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45707148164848665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4580129288779142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6745930126062443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0570409434633756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3160537380662858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15609461918380263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.19678060727856322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0712730119713005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.111223116162651, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6170452235749604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0173249061927463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0216529803039434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.500444653453124, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5778324330744343, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7920012749979521, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.764808758049834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18915944014318753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3407701894530983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24165888255960566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28719300774480094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9824511642501104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09785375012846798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1224523740180752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5361405465296061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4907456858704178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0290628142627303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5542671988883761, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4196241753410535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9180517133578534, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.25771929993891407, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8781254123829852, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4448012828269325, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1152090011335547, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.453057423381247, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0580166598423133, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3769610688341216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18915944014318753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3407701894530983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5102165470270014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28719300774480094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8390458567281477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07043912351894915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4967148494304152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5775288678193904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1235925623998941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1244676391275803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8965797284565302, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.137834927491063, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.130846887227319, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.47905403793836043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.187293672934458, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9105991132921742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1042311087392656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6759406151453944, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07782182083367961, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3769610688341216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18915944014318753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3407701894530983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24165888255960566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8624265699241809, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08112560203289165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07043912351894915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4967148494304152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4253841543287589, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4907456858704178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1244676391275803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8965797284565302, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1863352665603122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.130846887227319, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.34094325941363046, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7291330831938843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9105991132921742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0508818428899567, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2733130986987979, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3639878873879978, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.764808758049834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.020386255498866107, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01155550128100069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1926394537683892, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28719300774480094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.12448504152659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012226302874143197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8477473148537484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5361405465296061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4907456858704178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0290628142627303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5542671988883761, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4196241753410535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9180517133578534, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.25771929993891407, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8781254123829852, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4448012828269325, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1152090011335547, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2607803044805371, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3639878873879978, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3769610688341216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3425325186478985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23152020097841697, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24165888255960566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40005109246262804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.12448504152659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07043912351894915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4967148494304152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.606720443994854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1235925623998941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1244676391275803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8965797284565302, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22401995802578178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.130846887227319, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.47905403793836043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.187293672934458, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9105991132921742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1042311087392656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.002172668228094976, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.508980663688856, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.892152363066444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18915944014318753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3407701894530983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07261338672705425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5005689268454504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8390458567281477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17078966598503564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4967148494304152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6104427090648725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3245501071987646, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.4450314174467067, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2044515155230138, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7323728614887284, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.315987573337371, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.116115828013857, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.187293672934458, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9105991132921742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1042311087392656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.002172668228094976, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2678836240922725, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.892152363066444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18915944014318753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3407701894530983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24165888255960566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28719300774480094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8390458567281477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012226302874143197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4967148494304152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.606720443994854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2194004806397822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1244676391275803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48702335569872623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7323728614887284, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.130846887227319, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.47905403793836043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0970155349832733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9105991132921742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1042311087392656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.002172668228094976, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43178623904871843, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.892152363066444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6614425882470435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3407701894530983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24165888255960566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28719300774480094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8390458567281477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012226302874143197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4967148494304152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5689867194895489, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4907456858704178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8209606630671888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2044515155230138, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4196241753410535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5935267207706532, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17831768797936492, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.41941174903290124, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4448012828269325, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3250027307062181, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08081834734398857, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3676961515549833, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.892152363066444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18915944014318753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7802629494495714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24165888255960566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28719300774480094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6147920730441014, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2266114746674555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4967148494304152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5689867194895489, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4907456858704178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8209606630671888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2044515155230138, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7323728614887284, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.315987573337371, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.25771929993891407, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9063239988860844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9105991132921742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1042311087392656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.002172668228094976, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.560959596403718, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.892152363066444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18915944014318753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3407701894530983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24165888255960566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28719300774480094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8390458567281477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012226302874143197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4967148494304152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5689867194895489, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6477417738059816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8209606630671888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2044515155230138, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7323728614887284, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.315987573337371, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2005370469368371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.187293672934458, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2665886121468788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1042311087392656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24082669449477745, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.560959596403718, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.260127822503285, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18915944014318753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5889257789423552, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.599026701195267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4163339248421577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.12448504152659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21242971516408884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8477473148537484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.107183386307445, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4907456858704178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5894689685195527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8965797284565302, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8294233877041541, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.802949225564184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32430681942414824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2826986009661636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9105991132921742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1042311087392656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2607803044805371, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3639878873879978, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3769610688341216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18915944014318753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3407701894530983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5014317601559326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28719300774480094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8390458567281477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012226302874143197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4967148494304152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.606720443994854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1235925623998941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1244676391275803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2044515155230138, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2683501663653281, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.130846887227319, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.47905403793836043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.187293672934458, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1100879698592452, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1042311087392656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05722493643189996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.560959596403718, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2486049550839606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7940194866814544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23152020097841697, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24165888255960566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4163339248421577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.12448504152659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012226302874143197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8477473148537484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.107183386307445, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1354584858020873, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5894689685195527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8965797284565302, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6279769905154913, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.802949225564184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.25771929993891407, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5225129728698583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9105991132921742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1042311087392656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2607803044805371, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2989576877413713, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.764808758049834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18915944014318753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3407701894530983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24165888255960566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28719300774480094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8390458567281477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09785375012846798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1224523740180752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9250480275315043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4907456858704178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1244676391275803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8965797284565302, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.137834927491063, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9180517133578534, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8781254123829852, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4119938418173774, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1042311087392656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.002172668228094976, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3419590274999061, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.892152363066444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7707109266535177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1268888822833145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24165888255960566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4163339248421577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.12448504152659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012226302874143197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8477473148537484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5689867194895489, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4907456858704178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5894689685195527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8965797284565302, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7323728614887284, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09767543309885807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8382289044328335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2882053901870638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9105991132921742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.484866654902172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3341392920362174, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3639878873879978, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.429612280929198, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18915944014318753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23152020097841697, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24165888255960566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4163339248421577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46326571870315114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07968665579046158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8477473148537484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0041731421596642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4907456858704178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8209606630671888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8965797284565302, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1863352665603122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.983346497840281, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2243215832201816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.187293672934458, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9105991132921742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8058333078045561, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2607803044805371, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3639878873879978, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.7680467241277666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9815157198262363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7340848826140365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06515247136279498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5472543617647139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0254100231196763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1669896918634484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6390821416369759, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4005464063484623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7436547081701351, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6619558410392019, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2528170216787213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.013279934577251407, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6292848141009293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6478615967627975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06127808030014792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9489467642533234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4970960786577563, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.28459217468342823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.33725905925699107, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.9129888217083417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6250069145360229, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8837329771910922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06515247136279498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0001707768412298, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0254100231196763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.314727990610579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6464742194289922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4005464063484623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7436547081701351, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2305576253189927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2528170216787213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.013279934577251407, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.555396093702501, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8290757949890107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06127808030014792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8891695057162228, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9922088262075475, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5625587547015578, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2585429901928642, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4108773408845714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9644329073880777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8837329771910922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06515247136279498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0001707768412298, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0254100231196763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.9147614650709475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7310875674974349, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4005464063484623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7436547081701351, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6619558410392019, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2528170216787213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.013279934577251407, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.555396093702501, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6478615967627975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48496038236091193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9549786849435635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9922088262075475, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.823347855935467, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.6236307858751506, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.860294277771731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9880775964438165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7340848826140365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6335788515910923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0001707768412298, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0254100231196763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1669896918634484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6464742194289922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4005464063484623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5604039375651981, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6619558410392019, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2528170216787213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.013279934577251407, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.555396093702501, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6478615967627975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06127808030014792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9489467642533234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.1256053943862407, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.773322659219626, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.33725905925699107, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.7680467241277666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5778938849886637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8837329771910922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06515247136279498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0001707768412298, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.207844520408102, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.9147614650709475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23429097175743707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.954209488381444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0105219272640196, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6619558410392019, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2528170216787213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.013279934577251407, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1473603602458828, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6478615967627975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06127808030014792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9713289411990196, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.8207689361709614, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4260556962475244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0301825863250706, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.114069507640139, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9815157198262363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8837329771910922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06515247136279498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9920308329223968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7906138798970468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.9147614650709475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6464742194289922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.937185226136588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7436547081701351, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6619558410392019, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2528170216787213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.013279934577251407, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.555396093702501, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5670353504329927, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6623091118996064, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8891695057162228, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4970960786577563, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.28459217468342823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5962162212743043, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.0863620973082595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2902437558848373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6765979402193901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06515247136279498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8771018254929119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1504675244866065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.9147614650709475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6464742194289922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4005464063484623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7436547081701351, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3682147407615022, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2528170216787213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18678968091431933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.555396093702501, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6478615967627975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2358553003232513, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4753744341174393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.1122170176115462, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09116528517836014, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.6236307858751506, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.7680467241277666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9815157198262363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08551656402281327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06515247136279498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5472543617647139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8088695250465909, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1669896918634484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.643317121572158, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4005464063484623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7436547081701351, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6619558410392019, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2528170216787213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.013279934577251407, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6292848141009293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30677858315626444, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.127197273385813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9489467642533234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4970960786577563, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.28459217468342823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5962162212743043, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4884560515169327, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3629233182800582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6521467144470605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06515247136279498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0001707768412298, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0254100231196763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8329092788972312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6390821416369759, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4005464063484623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7436547081701351, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6619558410392019, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5767893770018907, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8369666109153472, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6292848141009293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6478615967627975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06127808030014792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43826126847830427, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4970960786577563, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7570466454647264, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.33725905925699107, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.379153850114936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9644329073880777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6744838116522167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06515247136279498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5472543617647139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0254100231196763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1669896918634484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7300419076373854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7578610694231895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7436547081701351, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6619558410392019, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2528170216787213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.013279934577251407, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.555396093702501, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6478615967627975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06127808030014792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4579721446870764, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4970960786577563, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34942515303426924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17087299465105882, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.7680467241277666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9815157198262363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0793320334646206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06515247136279498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0001707768412298, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0254100231196763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.9147614650709475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6464742194289922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.531416480773258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7436547081701351, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6619558410392019, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2528170216787213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.013279934577251407, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6292848141009293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6478615967627975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06127808030014792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6844425498658901, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0844377813983863, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.28459217468342823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.6236307858751506, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.9129888217083417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9815157198262363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7340848826140365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5541201063331452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7450731880789863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0254100231196763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.047635315346142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6390821416369759, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4005464063484623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7436547081701351, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6619558410392019, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2528170216787213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.013279934577251407, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6292848141009293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6478615967627975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06127808030014792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5641710897353445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4970960786577563, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4260556962475244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.33725905925699107, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.7680467241277666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9815157198262363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7340848826140365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06515247136279498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5472543617647139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0254100231196763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1669896918634484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6390821416369759, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4005464063484623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7436547081701351, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6619558410392019, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2528170216787213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4126616438340775, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6292848141009293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6478615967627975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06127808030014792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9489467642533234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.922929436076364, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6375690442322762, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.33725905925699107, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.7680467241277666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9644329073880777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7340848826140365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06515247136279498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3226569457121121, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0254100231196763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.9147614650709475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15254705264708823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4005464063484623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7436547081701351, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6619558410392019, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8551559603905514, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27696604981470346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.555396093702501, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6478615967627975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6586771928613551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8891695057162228, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.2476172205773444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.28459217468342823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5433513991248928, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2218666562114262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8353010143269884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5559313089600253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3046567545226455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.061938652128014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10705063681868843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5208754896027805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3282973189857894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11631365958005235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3174489565563504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9862375576669643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14494833175014854, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5468002173002018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03919215457988967, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6431427766207629, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19205377423543268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5549192785746975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47529409227060315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.622694175666246, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2710605470136367, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2218666562114262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1442163905936065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5559313089600253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3046567545226455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13539432768889542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29096221761567054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5208754896027805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2269419477582935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14844416036598096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44084989790514406, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.703599543780196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14494833175014854, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5468002173002018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7086580789119588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3323793744610762, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6792339759114605, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5549192785746975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3595127726700973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4125319023949396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.008706761865264256, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9772083999249974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02355329256636185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5559313089600253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3046567545226455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.061938652128014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10178504273926585, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3075603786821236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.165925065770559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14844416036598096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2743925769157664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6703157708696774, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7443573051417378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5468002173002018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7086580789119588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6431427766207629, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19205377423543268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9161623007410504, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47529409227060315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.2320163661267007, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1856559083928426, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8300696813037058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8353010143269884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4783993983008705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3046567545226455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2256299333886123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10705063681868843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4520082045873408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3282973189857894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11631365958005235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5955906080784517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9862375576669643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.481673501212983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5468002173002018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03919215457988967, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6431427766207629, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16106194011174552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7348277179149372, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4174047608879068, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8250899288429434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9187239220657442, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0312777295085644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8353010143269884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5559313089600253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.146378982325614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.061938652128014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10705063681868843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5208754896027805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3282973189857894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11937197880852027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3174489565563504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5450719622272744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10951086947002087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5468002173002018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03919215457988967, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2292943628401123, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19205377423543268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10092302783233531, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47529409227060315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.622694175666246, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2710605470136367, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2218666562114262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2066225042588051, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2376404477040666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3046567545226455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7506774504891285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6372558946064617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6706413502543321, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9233130147393666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11631365958005235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31072581948517786, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7539098345786825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.481673501212983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7249978589483275, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03919215457988967, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6431427766207629, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16106194011174552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26184026774517344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4533441218430305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4125319023949396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2710605470136367, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9772083999249974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17017434850151889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7305086953298268, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1809476276078779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.061938652128014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4053530175099514, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.589667822080013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3282973189857894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11631365958005235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3985960910926491, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7747508077142629, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24863150088730512, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5468002173002018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7086580789119588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6431427766207629, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.370939963014295, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5549192785746975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6539743285472464, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4125319023949396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2710605470136367, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2218666562114262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02355329256636185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2376404477040666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1809476276078779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13539432768889542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.056472443390402804, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.187520076022932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2269419477582935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17976433382662638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5955906080784517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9862375576669643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3181736002122967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5468002173002018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03919215457988967, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6431427766207629, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.445210570946432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6068356313898744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4174047608879068, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4125319023949396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2710605470136367, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9772083999249974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02355329256636185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7305086953298268, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1809476276078779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13539432768889542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0552995909732006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.187520076022932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2269419477582935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14844416036598096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3985960910926491, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7539098345786825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2569289765241448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5468002173002018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7086580789119588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3648285307478571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6792339759114605, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26184026774517344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3130387737995114, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.939117594253503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2710605470136367, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9772083999249974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02355329256636185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7305086953298268, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1809476276078779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.01922121532442586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7679771023981942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.187520076022932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2321483039170125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14844416036598096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3985960910926491, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7747508077142629, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42097278302494134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5468002173002018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7086580789119588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2719027287732889, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.445210570946432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6068356313898744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11184390548104572, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4125319023949396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2710605470136367, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.682348885125147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17477249916395032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.251626439060024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6311736355102429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1983768477619139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6046624213124969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8999825823015879, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5707370117678816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3702071039881274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019534034573137793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3022907958879334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4311186131286815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.039995126467748, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1398784927382626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5591467256208877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.033887761849545, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13392322888296393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2604978059962564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7482898434459475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9860458549407629, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.682348885125147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17477249916395032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.251626439060024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6311736355102429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1983768477619139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6046624213124969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6373671570202228, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5707370117678816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3702071039881274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019534034573137793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3022907958879334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4311186131286815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.039995126467748, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1398784927382626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5591467256208877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.033887761849545, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13392322888296393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2604978059962564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7482898434459475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9860458549407629, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.682348885125147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17477249916395032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1457083100536986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6311736355102429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.090002859099726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6046624213124969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8999825823015879, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5707370117678816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6897901645939096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019534034573137793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3022907958879334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4311186131286815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.039995126467748, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1398784927382626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5591467256208877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.033887761849545, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13392322888296393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2604978059962564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4929066425427555, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8981710350127299, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.870500242541873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17477249916395032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8200604901258661, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6311736355102429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.540077088006246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6046624213124969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8999825823015879, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8354577866211728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3702071039881274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25400609141666264, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3567866782330512, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4311186131286815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.039995126467748, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.064203392304079, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2601742311301271, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.803509638258698, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15819644802831015, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2604978059962564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7065828581785685, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9860458549407629, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.870500242541873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17477249916395032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.251626439060024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6311736355102429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6443826258670011, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6046624213124969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7488757132071131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8354577866211728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.752297020645211, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019534034573137793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3022907958879334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8015952036387914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.039995126467748, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0661618055223285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7312437335636719, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.803509638258698, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15819644802831015, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2604978059962564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7482898434459475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9860458549407629, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.279158459828641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17477249916395032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.251626439060024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6311736355102429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8771993078122283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6046624213124969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2948442047107114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8919034386526934, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3702071039881274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019534034573137793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3022907958879334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4311186131286815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7125815816965688, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1398784927382626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49138806976710336, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.803509638258698, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13392322888296393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2604978059962564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7482898434459475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9860458549407629, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.580154705529762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17477249916395032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8200604901258661, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6311736355102429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1983768477619139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0313141648800133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4261639811234473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.886608714877994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6690497448248582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9918237516410902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8796985288789967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5266057412596168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.039995126467748, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7204833955279666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5591467256208877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.033887761849545, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.36061988934441835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2604978059962564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.533943416695367, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04497980480732089, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.454611379483613, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17477249916395032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8200604901258661, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6311736355102429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1983768477619139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39952154859070593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8999825823015879, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8354577866211728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3702071039881274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019534034573137793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3022907958879334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4311186131286815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.039995126467748, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1398784927382626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5591467256208877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3220995418412365, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15819644802831015, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2604978059962564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7482898434459475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9860458549407629, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.870500242541873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17477249916395032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8200604901258661, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6311736355102429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1983768477619139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6046624213124969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8999825823015879, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8354577866211728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3702071039881274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8349929183495466, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7551555121107035, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4311186131286815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.039995126467748, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1398784927382626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5591467256208877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.803509638258698, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15819644802831015, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2604978059962564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7482898434459475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9860458549407629, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.870500242541873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17477249916395032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8200604901258661, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6311736355102429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1983768477619139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6046624213124969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8999825823015879, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8354577866211728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7192689173739406, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019534034573137793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3567866782330512, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4311186131286815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.039995126467748, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1398784927382626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5591467256208877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.803509638258698, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15819644802831015, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.597518270522187, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7482898434459475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9860458549407629, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.682348885125147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17477249916395032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5698983638477695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1287978822535885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0311312686624197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6046624213124969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7421445853814093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5707370117678816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3702071039881274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019534034573137793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3567866782330512, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4311186131286815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9554544311578854, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1398784927382626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5591467256208877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.672261609621707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05703791713381079, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2604978059962564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7482898434459475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9860458549407629, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.98239570620664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17477249916395032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6328782197101546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6311736355102429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9169970468233317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2100211582555735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8999825823015879, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8354577866211728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.946858068477188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019534034573137793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16148295574174584, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4311186131286815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.039995126467748, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1398784927382626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5591467256208877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.803509638258698, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15819644802831015, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0062430498503492, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7482898434459475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9860458549407629, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.682348885125147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17477249916395032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08166291557664754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6311736355102429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1983768477619139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.311516571257475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8999825823015879, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5707370117678816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3702071039881274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019534034573137793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3022907958879334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4311186131286815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.039995126467748, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3074030155087133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5591467256208877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.033887761849545, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13392322888296393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2604978059962564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7482898434459475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9860458549407629, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.784802355941678, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17477249916395032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.251626439060024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6311736355102429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1816877094026481, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6046624213124969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2820968326936593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4283551441915212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7775545807572157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019534034573137793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3567866782330512, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4311186131286815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.039995126467748, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1398784927382626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5591467256208877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.803509638258698, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15819644802831015, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2604978059962564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7482898434459475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9860458549407629, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.404146504184205, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6788893057950445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.374502742555676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3266437242540109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5199399371082207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2365556116560006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7162553843603197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25060576684503727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.936357147921309, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7225505519465456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7636532998665111, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6840250673536687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3377413775438083, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6775351901931801, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0810365010084273, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.273203182206029, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.36796082353593723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4004241429498572, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6597689552634107, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8898961784894805, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.750404919350079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6788893057950445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26334038528520787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3266437242540109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5199399371082207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.612897727433622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7162553843603197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25060576684503727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.936357147921309, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7225505519465456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7636532998665111, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6840250673536687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3377413775438083, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6775351901931801, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34067219719159936, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.273203182206029, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.36796082353593723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4004241429498572, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.975128217588085, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8898961784894805, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.750404919350079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6369121959976651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6068531467088167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3266437242540109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5085819531862266, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2365556116560006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6756329649814417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25060576684503727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.936357147921309, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7225505519465456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7636532998665111, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6840250673536687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3377413775438083, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6775351901931801, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34067219719159936, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.273203182206029, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.36796082353593723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1501309569718945, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6597689552634107, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.074660198518734, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.750404919350079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6788893057950445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.318745343924066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3266437242540109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5199399371082207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2365556116560006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7162553843603197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25060576684503727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.936357147921309, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09465319982510412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3052026725529182, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6840250673536687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3377413775438083, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6775351901931801, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34067219719159936, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.273203182206029, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.36796082353593723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5356201821471187, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6597689552634107, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8814636797941541, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.750404919350079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6788893057950445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.159148708373641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08538477911338183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5199399371082207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5571115969773093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.94127897466688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25060576684503727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.936357147921309, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5895962879866526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7268025974048542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.31442702636152653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3377413775438083, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6775351901931801, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5604757923444369, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.273203182206029, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.36796082353593723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4004241429498572, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.1528488443033993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9241344671644418, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.750404919350079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6788893057950445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.374502742555676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4319066146963719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5199399371082207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2365556116560006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3375251570694997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25060576684503727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.936357147921309, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00473736828013982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7636532998665111, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5473199523906342, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3377413775438083, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6775351901931801, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34067219719159936, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.273203182206029, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.36796082353593723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4004241429498572, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6597689552634107, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8898961784894805, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.750404919350079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6788893057950445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.374502742555676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3266437242540109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5199399371082207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7763036542452988, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7162553843603197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25060576684503727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.936357147921309, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7225505519465456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7636532998665111, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6840250673536687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3377413775438083, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4397950774334656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13731747698890281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.273203182206029, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.36796082353593723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4004241429498572, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6597689552634107, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8898961784894805, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21978996992134026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7136994001619743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7239834126101521, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07499198045109517, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8243603571058048, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40288470987566594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1706268323633924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.694073125699739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6382548995509378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21599130054022309, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08225433466588306, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8567529088027305, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22782103543066046, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5912641335972473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6170452235749604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4517006706352931, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.027075177154826102, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.14067921304653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7653648718361017, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7499104994373589, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6085292236644638, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6492066938496814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7239834126101521, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07499198045109517, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15215409030688454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40288470987566594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1706268323633924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.694073125699739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1197931729391621, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0767136661801788, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.559727300123307, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2603215376185354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9933945971155002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5912641335972473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6170452235749604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4517006706352931, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.23984387843656063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.500444653453124, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7653648718361017, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7499104994373589, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21978996992134026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6492066938496814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6156266746611615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.018963541417965857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12091004390966464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40288470987566594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1706268323633924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.694073125699739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6382548995509378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5708758139853186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08225433466588306, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32289124952281867, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.291928200443455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5912641335972473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8549735407499549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5459417750165163, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.23984387843656063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.500444653453124, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7653648718361017, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7499104994373589, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9211438840092379, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7622466884104055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7239834126101521, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4613417455054801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15215409030688454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40288470987566594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1706268323633924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.694073125699739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6382548995509378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21599130054022309, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08225433466588306, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4444695515465792, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9959994280197972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.569194779880017, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6170452235749604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4517006706352931, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8934327828675284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0920949412529026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7653648718361017, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7499104994373589, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21978996992134026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6492066938496814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9949431174093945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6970852239936813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15215409030688454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40288470987566594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1706268323633924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.694073125699739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6382548995509378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21599130054022309, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08225433466588306, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2603215376185354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1986240201969158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5912641335972473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6170452235749604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4517006706352931, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44276585717255346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.500444653453124, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7653648718361017, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1924200884028877, enabled: true}
species:
  - id: 95
    best_fitness: 10
    last_improved: 91
    created: 74
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008]
    representative:
      id: 9901
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.767298465653056, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8987856499836717, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.6771551406947574, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7684135523758395, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.20979726067763832, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3667192211173893, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.7637353319804188, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3771244831808358, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5390842881799915, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7007830040315275, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.43108869988649756, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0305531436680573, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8178399262622935, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.49971796471298713, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.0630271719071929, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.0777104716687105, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7687804532010234, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7131076950742756, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 4.4807330320306775, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.4822059859652785, enabled: true}
  - id: 105
    best_fitness: 10
    last_improved: 90
    created: 79
    members: [10009, 10011, 10013, 10014, 10015, 10016, 10018, 10019, 10020]
    representative:
      id: 9911
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.750404919350079, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.49115616507091764, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.374502742555676, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1375302119334827, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5199399371082207, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.4767166917883556, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.80206929273631, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2183591155036524, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.8219040038013286, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.4106507316550112, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.6570812438887579, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6840250673536687, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.0724968774238217, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.103572909959928, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.4539221221630539, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.9570060514751875, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.36796082353593723, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.32680569892166367, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.181920739611062, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4565398196370081, enabled: true}
  - id: 115
    best_fitness: 8.57460699683786
    last_improved: 90
    created: 84
    members: [10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033]
    representative:
      id: 9930
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9962334617082473, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5623618868363367, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.545458909533874, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.308071179500698, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0891516290825296, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2648399230537134, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4580129288779142, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.694073125699739, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0570409434633756, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9443566112697479, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.15609461918380263, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.19678060727856322, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0712730119713005, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.111223116162651, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6170452235749604, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.0173249061927463, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.0216529803039434, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.500444653453124, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6609140504054423, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5795664479848912, enabled: true}
  - id: 117
    best_fitness: 10
    last_improved: 86
    created: 85
    members: [10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049]
    representative:
      id: 9945
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.892152363066444, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.18915944014318753, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.3407701894530983, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.24165888255960566, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.28719300774480094, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8390458567281477, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.012226302874143197, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4967148494304152, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5689867194895489, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.4907456858704178, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.8209606630671888, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2044515155230138, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7323728614887284, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.315987573337371, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.25771929993891407, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.187293672934458, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9105991132921742, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.1042311087392656, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.002172668228094976, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.560959596403718, enabled: true}
  - id: 118
    best_fitness: 10
    last_improved: 87
    created: 86
    members: [10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063]
    representative:
      id: 9960
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.9129888217083417, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9644329073880777, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7970500749708995, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3399349135554748, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0001707768412298, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0254100231196763, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.9147614650709475, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6464742194289922, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.4005464063484623, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7436547081701351, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6619558410392019, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2528170216787213, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7752882664888563, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.555396093702501, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6478615967627975, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.06127808030014792, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.09190825533342217, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.4970960786577563, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9645681095059819, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.7384302656436748, enabled: true}
  - id: 124
    best_fitness: 8.449970435800948
    last_improved: 98
    created: 91
    members: [10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073]
    representative:
      id: 9980
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.2218666562114262, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8353010143269884, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.2376404477040666, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.3046567545226455, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.061938652128014, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.10705063681868843, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.5208754896027805, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3282973189857894, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.11631365958005235, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5955906080784517, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9862375576669643, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.481673501212983, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.5468002173002018, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.03919215457988967, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6431427766207629, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.16106194011174552, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7348277179149372, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4174047608879068, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.622694175666246, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.2710605470136367, enabled: true}
  - id: 133
    best_fitness: 8.375803246125079
    last_improved: 97
    created: 97
    members: [10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087]
    representative:
      id: 9987
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 4.682348885125147, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.17477249916395032, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.251626439060024, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6311736355102429, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1983768477619139, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6046624213124969, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8999825823015879, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.5707370117678816, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.3702071039881274, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.019534034573137793, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3022907958879334, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4311186131286815, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.039995126467748, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.1398784927382626, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5591467256208877, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.033887761849545, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.13392322888296393, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.2604978059962564, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.7482898434459475, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9860458549407629, enabled: true}
  - id: 136
    best_fitness: 2.006182349620356
    last_improved: 99
    created: 99
    members: [10088, 10089, 10090, 10091, 10092, 10093, 10094]
    representative:
      id: 9914
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.750404919350079, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6788893057950445, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.374502742555676, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3266437242540109, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5199399371082207, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.2365556116560006, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7162553843603197, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.25060576684503727, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.936357147921309, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7225505519465456, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7636532998665111, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6840250673536687, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3377413775438083, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6775351901931801, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.34067219719159936, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.273203182206029, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.36796082353593723, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.4004241429498572, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.6597689552634107, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8898961784894805, enabled: true}
  - id: 137
    best_fitness: 1.8195358241807664
    last_improved: 99
    created: 99
    members: [10095, 10096, 10097, 10099]
    representative:
      id: 9938
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9962334617082473, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.0373210200099154, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.545458909533874, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.508566001887881, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.15215409030688454, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.012534257916505254, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4580129288779142, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.26459344792338696, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0570409434633756, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3160537380662858, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.08225433466588306, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4046107257547479, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.754362138421784, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.424359801231422, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6170452235749604, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5242498803096767, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.02066345915635215, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.4276234884261805, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.38375452562086254, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.12559024191383622, enabled: true}
  - id: 138
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10010, 10012, 10017]
    representative:
      id: 10010
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6359581560585954, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6788893057950445, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.0014204850440818, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5627963344931568, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.15421945080463445, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.03827742186047711, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.6735960225528368, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.23192306730248988, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.9219244571719059, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.38161373995592557, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.22382914628642303, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.5239566915937637, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.0724968774238217, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.103572909959928, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.34067219719159936, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.1130509077230197, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.007428684996262036, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.4004241429498572, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.2699436185129271, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8430934217917686, enabled: true}
  - id: 139
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10098]
    representative:
      id: 10098
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9211438840092379, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7622466884104055, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7239834126101521, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4613417455054801, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.15215409030688454, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.40288470987566594, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.1706268323633924, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.694073125699739, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6382548995509378, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.21599130054022309, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.08225433466588306, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4444695515465792, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9959994280197972, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.569194779880017, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6170452235749604, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4517006706352931, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8934327828675284, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.0920949412529026, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7653648718361017, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7499104994373589, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 288
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7450285932325629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29810246176020216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38289805491703466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6727929784595734, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39743810834447935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6992993026017628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22892646277614234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6755941919183182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.882514416299851, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44071864556407636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10139845274902348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.475931281111238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3298627397698392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8105354071549479, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06925076173372435, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3424792703837971, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41443566564385725, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6026628163810188, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6894951991928151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1462340032552656, enabled: true}
history:
  - [0, 0.021009251541871433, 0.0002911567176472695, 0.0021909050531427996, 0, 41, 3, 6, 20, 0]
  - [1, 8.991464056831164, 0.20999930373966116, 1.2222143872306657, 0, 196, 5, 6, 20, 0]
  - [2, 10, 0.690334304437285, 2.088378260266863, 0, 288, 5, 6, 20.01, 0.01]
  - [3, 10, 0.9852059183459531, 2.2684028820938464, 0, 300, 8, 6, 20, 0]
  - [4, 10, 1.1696498000694244, 2.153534572371762, 0, 400, 5, 6, 20, 0]
  - [5, 10, 1.3265824070806915, 2.445518765146375, 0, 509, 3, 6, 20, 0]
  - [6, 10, 1.2724077983059054, 2.3931822097791002, 0, 600, 6, 6, 20, 0]
  - [7, 10, 1.6115585706368734, 2.7701696280897576, 0, 700, 8, 6, 20, 0]
  - [8, 10, 2.0837222970019615, 3.2498351839802004, 0, 800, 7, 6, 20, 0]
  - [9, 10, 1.8275012572568394, 3.0134514047340253, 0, 900, 9, 6, 20, 0]
  - [10, 10, 1.9804421846518372, 2.9181982891579703, 0, 1000, 7, 6, 20, 0]
  - [11, 10, 1.4053705454886896, 2.7364287983630695, 0, 1100, 7, 6, 20, 0]
  - [12, 10, 1.955804443610383, 3.0180997458714045, 0, 1219, 7, 6, 20, 0]
  - [13, 10, 1.9392182830167533, 3.2212788154240726, 0, 1320, 7, 6, 20, 0]
  - [14, 10, 2.435178207489906, 3.493413716076335, 0, 1421, 7, 6, 20, 0]
  - [15, 10, 1.834648437689553, 2.878043174235722, 0, 1525, 6, 6, 20, 0]
  - [16, 10, 1.593869978361773, 2.937498961651068, 0, 1631, 7, 6, 20.01, 0.01]
  - [17, 10, 1.693538776876248, 2.814448052083299, 0, 1707, 7, 6, 20, 0]
  - [18, 10, 1.3716892304800234, 2.4794082212118056, 0, 1800, 7, 6, 20, 0]
  - [19, 10, 1.5283501063747522, 2.694024048559838, 0, 1900, 7, 6, 20.01, 0.01]
  - [20, 10, 1.9972984281039927, 3.171676230547827, 0, 2000, 6, 6, 20, 0]
  - [21, 10, 1.9603456576489149, 2.94904230417983, 0, 2100, 5, 6, 20.01, 0.01]
  - [22, 10, 1.8380860762796205, 2.7631509356619293, 0, 2200, 6, 6, 20, 0]
  - [23, 10, 1.8658005072171506, 2.687479882756279, 0, 2300, 6, 6, 20, 0]
  - [24, 10, 1.7860964134438628, 3.003068436886754, 0, 2400, 6, 6, 20, 0]
  - [25, 10, 1.8617518889798008, 3.033082340884468, 0, 2500, 8, 6, 20, 0]
  - [26, 10, 2.1519295976796484, 3.0951431729706846, 0, 2600, 9, 6, 20, 0]
  - [27, 10, 2.219046964172308, 2.9421463082427204, 0, 2700, 8, 6, 20, 0]
  - [28, 10, 1.7321548941266856, 2.6804683902603674, 0, 2800, 7, 6, 20, 0]
  - [29, 10, 1.7461215383196602, 2.704198555358726, 0, 2900, 5, 6, 20, 0]
  - [30, 10, 1.3556169480199276, 2.4264248664400787, 0, 3000, 6, 6, 20, 0]
  - [31, 10, 2.198513202073604, 2.8490938475071723, 0, 3100, 8, 6, 20, 0]
  - [32, 10, 1.9768888869007986, 2.8419988366456876, 0, 3200, 8, 6, 20, 0]
  - [33, 10, 1.8977684714432188, 2.8962893660489315, 0, 3300, 8, 6, 20, 0]
  - [34, 10, 1.805531893810371, 2.904444176715298, 0, 3400, 8, 6, 20, 0]
  - [35, 10, 2.0500241362973948, 2.9986812916363186, 0, 3500, 6, 6, 20, 0]
  - [36, 10, 1.919576559921849, 2.988136617806148, 0, 3600, 7, 6, 20, 0]
  - [37, 10, 2.3835035617969105, 3.2377873275273243, 0, 3700, 7, 6, 20, 0]
  - [38, 10, 2.069124228924972, 2.842085659064471, 0, 3800, 8, 6, 20.01, 0.01]
  - [39, 10, 2.0585956924806754, 2.946312798061941, 0, 3900, 8, 6, 20, 0]
  - [40, 10, 1.7315036436982336, 2.624082645775942, 0, 4000, 11, 6, 20, 0]
  - [41, 10, 2.359884039659055, 3.0460206114026716, 0, 4100, 10, 6, 20, 0]
  - [42, 10, 2.7062610826517504, 3.488724942054459, 0, 4200, 10, 6, 20, 0]
  - [43, 10, 2.3507568611678953, 3.234515520402406, 0, 4300, 9, 6, 20, 0]
  - [44, 10, 2.5087817435815194, 3.3253435405941763, 0, 4400, 7, 6, 20, 0]
  - [45, 10, 2.5534465208366064, 3.1891991789253114, 0, 4500, 10, 6, 20, 0]
  - [46, 10, 2.3108791027651923, 3.2596514231722944, 0, 4600, 8, 6, 20, 0]
  - [47, 10, 2.2980197727108913, 3.017679126616223, 0, 4700, 8, 6, 20, 0]
  - [48, 10, 2.4116658882010533, 3.2056976198879594, 0, 4800, 8, 6, 20, 0]
  - [49, 10, 2.2113646916566285, 3.2204937679615178, 0, 4900, 7, 6, 20, 0]
  - [50, 10, 2.062582660113785, 3.2179419884783305, 0, 5000, 8, 6, 20, 0]
  - [51, 10, 2.3678468891642868, 3.3998325844334474, 0, 5100, 6, 6, 20, 0]
  - [52, 10, 2.0986587416488005, 3.250250934496154, 0, 5200, 5, 6, 20, 0]
  - [53, 10, 2.6403509617792458, 3.5749641998507498, 0, 5300, 6, 6, 20, 0]
  - [54, 10, 2.980183981066893, 3.8393026386236615, 0, 5400, 5, 6, 20, 0]
  - [55, 10, 2.885750347118142, 3.8935280379065325, 0, 5500, 7, 6, 20, 0]
  - [56, 10, 2.2606631725013187, 3.33884439966265, 0, 5600, 8, 6, 20, 0]
  - [57, 10, 2.438043396808267, 3.2254041964182205, 0, 5700, 7, 6, 20, 0]
  - [58, 10, 1.8674563805968996, 3.0832900206380094, 0, 5800, 6, 6, 20, 0]
  - [59, 10, 2.4434881109140796, 3.5090929520758256, 0, 5900, 8, 6, 20, 0]
  - [60, 10, 2.349997343417751, 3.3940634511730257, 0, 6000, 7, 6, 20, 0]
  - [61, 10, 1.955916026113277, 3.0651636060308847, 0, 6100, 6, 6, 20, 0]
  - [62, 10, 2.721976362863208, 3.511905362677153, 0, 6200, 9, 6, 20, 0]
  - [63, 10, 2.48194139083098, 3.289183468588825, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 1.8940614400709428, 3.012512256923778, 0, 6400, 9, 6, 20.01, 0.01]
  - [65, 10, 2.743696529389882, 3.7062791150891727, 0, 6500, 8, 6, 20, 0]
  - [66, 10, 2.885637106477095, 3.76848789940475, 0, 6600, 10, 6, 20, 0]
  - [67, 10, 2.5121630270956263, 3.5449881800036884, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 2.508355710614873, 3.6201554309938624, 0, 6800, 7, 6, 20, 0]
  - [69, 10, 2.11359222066584, 3.369188456654129, 0, 6900, 7, 6, 20, 0]
  - [70, 10, 2.677930083914905, 3.392296342739949, 0, 7000, 8, 6, 20, 0]
  - [71, 10, 2.6714419516178727, 3.520882523238379, 0, 7100, 8, 6, 20, 0]
  - [72, 10, 2.6511519976772, 3.553702570377074, 0, 7200, 6, 6, 20, 0]
  - [73, 10, 2.662545025058588, 3.4090246496651004, 0, 7300, 7, 6, 20, 0]
  - [74, 10, 2.349406550331778, 3.222502349793356, 0, 7400, 9, 6, 20, 0]
  - [75, 10, 2.347403520480404, 3.2963397773338334, 0, 7500, 12, 6, 20, 0]
  - [76, 10, 2.9306185125232553, 3.3550521180283774, 0, 7600, 12, 6, 20, 0]
  - [77, 10, 2.3333567331678555, 3.1916136171118765, 0, 7714, 11, 6, 20, 0]
  - [78, 10, 2.207526210758821, 3.432761533834684, 0, 7808, 8, 6, 20, 0]
  - [79, 10, 2.759764899946906, 3.410672795917039, 0, 7909, 9, 6, 20, 0]
  - [80, 10, 2.6499947455206763, 3.555228514715326, 0, 8000, 9, 6, 20, 0]
  - [81, 10, 2.565932875107018, 3.2659758939912313, 0, 8100, 10, 6, 20, 0]
  - [82, 10, 3.1622242942099494, 3.548658177948545, 0, 8200, 11, 6, 20, 0]
  - [83, 10, 2.8884741388060644, 3.5132693482856303, 0, 8300, 11, 6, 20, 0]
  - [84, 10, 2.3732213510214466, 3.3236233825057195, 0, 8400, 10, 6, 20, 0]
  - [85, 10, 2.272921218954953, 3.3025457823123565, 0, 8500, 12, 6, 20, 0]
  - [86, 10, 2.3519831756994547, 3.46834408861609, 0, 8600, 14, 6, 20, 0]
  - [87, 10, 2.829700825419771, 3.377802710852611, 0, 8700, 11, 6, 20, 0]
  - [88, 10, 2.7140286403476765, 3.4309050732906674, 0, 8800, 11, 6, 20, 0]
  - [89, 10, 3.257621196337971, 3.605300950229492, 0, 8900, 10, 6, 20, 0]
  - [90, 10, 3.6270938204598284, 3.7836792616081736, 0, 9000, 8, 6, 20, 0]
  - [91, 10, 3.1795355864117836, 3.654261819539213, 0, 9100, 13, 6, 20, 0]
  - [92, 10, 2.9914131474911687, 3.8100671487934066, 0, 9200, 11, 6, 20, 0]
  - [93, 10, 2.780663903226611, 3.628279285937795, 0, 9300, 11, 6, 20, 0]
  - [94, 10, 2.7858996391349495, 3.68542364717178, 0, 9400, 9, 6, 20, 0]
  - [95, 10, 3.191732296170545, 3.6049237823957303, 0, 9500, 9, 6, 20, 0]
  - [96, 10, 2.3824093393884267, 3.3718669157518453, 0, 9600, 12, 6, 20, 0]
  - [97, 10, 3.264334758218666, 3.7949172515757, 0, 9700, 9, 6, 20, 0]
  - [98, 10, 2.5271890316841845, 2.984117891947117, 0, 9800, 9, 6, 20, 0]
  - [99, 10, 2.1891534566518773, 2.8479887836313016, 0, 9900, 9, 6, 20, 0]
# checksum d4a5340b7ac09a0f
