taugait_checkpoint: 1
generation: 99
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

rng: 1936115874423843513 5466816775677867450 13396178748431659320 16365650004028210215 12229549917591488988 7538860589642201228 17357960812466256224 1499622326808235094 11659208702069629963 3406354250192484172 6911720093804403474 2730217483702042945 11799000654837225457 10646773216606336535 11411347381550185806 8868133213335704592 1251982921141732014 14440930280818443115 11241232967347527558 1425981105342181208 1573257108478199583 13953746271382545627 17609491640661632273 7392477402702888015 421034342127561333 15633949839261279191 12356447775999883178 17885527561459384779 2378390081982675509 4007973688386551773 9951809399509097663 11790395196221313144 992956988503581221 6418907442117039590 10598529039406648045 18161937727125298887 15480968585130923696 4045006788260218159 15665478579268327971 5212944469761445460 14160305312046602943 3842739314221564336 7037319721765203673 18013889045431797730 15896686559530433499 6101684605780476255 8840764254853492850 7433608413377796774 11425265223056793567 12730604217175075295 6565912615038744601 3710644613818751120 18044421663292778024 7057913690108958699 17607642751673423037 6295691004185513616 13786227950714328013 14588767701334266111 4635924667890271168 2772589415570214511 326404616532417558 13827881935540594050 5050962566735793918 3120930911816652856 14095569963600901780 2330679623466384055 6570782865587745289 17836766413598798141 715596983006106849 17489025382249156371 399699357035774223 10946528223088714989 15670669448464359889 2178252048697247836 12528363973911638998 16529409039573300485 13034088847700966210 605581036740088335 144081579064623899 12448235516204423404 15375120555903114133 6054869149360702676 1411136320081790602 14218504148336108559 4590313562985444500 707046034080035198 6110268702174314432 295987159462335825 11495390007146053180 3504330647692129222 1795818887329786467 262337708330704536 18030903805650436633 7642826304551407778 4779188449464523221 7445831385965473219 3508125288239616254 8366269117796593936 8315892624424410270 6391236567605583777 8630390501691887856 8071844080928837868 5194081508146292689 3371517192079696309 11081175050916376909 7660378024649871754 17906171180511392718 7415680163956814225 1210702501012327376 7055618330559325799 6310612516561228915 17204758680439720561 16226050156678024528 11975905382989713506 7316436143592316780 1710636078090345114 12876486718481166591 13544503792007727644 12283960303222906812 222158646128224142 16614465967954870475 1287450222584695052 4291754207898991344 11371144924190510403 15356517820370071344 14888714590885323962 2085421530923477623 15067646027293185252 12280819020587177984 17415392195705602229 7743982020535427105 2545541586025608562 14895895894009373826 16247193522914902672 10540016014834062310 1300246861474595079 8790463841281583711 9216771769601384300 902462808292316600 4185756695489386372 1250113147446159825 14733213611567680478 2268631793037948896 14253273905098253978 14971135722082459504 9957743688825371351 3487157826212829027 3246093128104448850 4107895540390269519 16270325414479988421 12624221376362417941 2833962305569569261 8918168240581293571 14443162826230259460 12983882094144338938 2829263824667038264 8382324887461331226 3841087483464417024 18110272455291091467 9267493614873898977 6712864338057871571 13665353931999074871 773739676677628137 11351700781238958202 2180443493669550730 6268200712136831040 9661439760491356094 8001464691925540710 10692647561130377141 15901575509367786366 15966904595064772687 6572683539895441409 11320474140212847694 8940290755309426150 6710236352355256197 4226307087183359148 2245443538582432116 16564409553610254120 16693979510885420136 9674489672491750534 2891762760588109968 10163435545509579442 17560364524304130725 15126403192527038347 1204019777180292131 4921226240735887183 5787010646722304253 16996472499738480895 5249584124913690729 13103425875213980146 15341326592648140787 10093972676798159170 7970877388336636117 4759005550828830105 17942455823295883864 13309741283853913415 1771202407085583210 703757538959457557 873197292284356358 13136756591593505280 5166318900118508137 16454021888045086938 9946595727637207019 4563169084614523384 13449430491108659332 11895072309862644596 3430168403740417508 17890480270270010878 15469139157217578857 12551398763371420919 7948164460829604567 9752730185013993195 5408744561499447723 14908478449370182817 17919617965301690921 8738001051667925289 8593346035815357311 5843766990488519291 11615208965244901793 13278759167125445524 3976842740435987621 12205158354459492545 9657418015334339724 16807371113480802130 4757303358796187681 14905821546415354341 2881687931652389171 13099371954378254862 6270201533328086568 84973393148927961 15256816063411145918 14196088657879241385 2812965493424191503 12943416581464699432 1076697592517145425 17636654665182288247 16850394052754836974 7303020373803418757 3288493351051839822 3532730295876346490 15704159302023490596 17906013068847367115 17646028731075514181 5027158008348297338 15266078524577917051 5901929824590159324 7394986636627215756 16576885095195957250 5845915061547541631 6288686051079989593 16928291638699727279 15835124747894588527 5875283855248660711 13305903504689191260 9045262336589584868 5137958392782013022 15857955617552242159 18009737658481505877 3646362694496724412 4876567174383960 8694471293462387834 9091244215861905187 7495860501216715565 3652056040075267484 2847836507004175073 6081012871323965945 3815226550108991106 6813149031921523495 5101742178818442095 6653369496032934887 17361564875628714655 15382515081388025204 10848807242682671971 2682570315878689012 3751195651749857212 9982770622234536753 15442912927257144495 14212961438246284375 11948869638498569991 11798092719287339785 6130540054048696169 17649787343012572265 656485629509632575 17603334319214063015 2595272239853412647 17305449606284492898 10054989533406885459 1533098942740706069 13796876686469381373 2829325747732366564 17351954270993662960 17037003955591340252 16105301431931300483 13569045342120864752 6406919334332806601 5512466469494540723 1599943215800176739 14018638648818623607 4408279371846290029 15733410611144872605 11723633099040641277 2936186163581680332 5313818820972844981 2833204919452919536 11764624692463011821 2141229218090814048 9473274863937882263 10341082389549078639 6835088415827450636 18116659991751132018 11378481670581666880 13804479937534615181 104
next_genome_id: 10000
next_species_id: 47
threshold: 6
innovations:
  next_node: 14
  next_innovation: 25
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 7, 10], [1, 11, 19], [2, 5, 2], [2, 6, 7], [2, 13, 23], [3, 5, 3], [3, 6, 8], [3, 10, 16], [4, 5, 4], [4, 6, 9], [4, 12, 21], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 18], [10, 6, 17], [11, 5, 20], [12, 5, 22], [13, 5, 24]]
  splits: [[0, 5, 9], [0, 6, 8], [1, 5, 11], [1, 6, 7], [2, 5, 13], [3, 6, 10], [4, 5, 12]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.37966419130966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5495754062559676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0663845183682805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.366818775520549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7447790118008881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2315885487142204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3990861835538414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6066295097560401, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2599030040311288, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.817193500649792, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7447790118008881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19028588866055773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7484308052091052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6306521541313838, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.49427138418746647, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2096124039723233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4142947250013075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5410712146522798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2023449984481274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7484308052091052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2067652569259738, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11970005192363364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.524168316026458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6763720748190367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2732443917955725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0865425592512246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20785004996168668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8226686590120987, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.347377059786543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0088828149394544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5650281681219105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.785023004865369, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7484308052091052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03594065731954321, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9922998893013177, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5495754062559676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.212742510015598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.366818775520549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.547273295950323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13494125327669837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11912710698325335, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.99961581534147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42797557886375726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2599030040311288, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7010610312345018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04940036563824213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.37966419130966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3872408460320913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2728305304307548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.532589675477885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8515653863772159, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30073884763325326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5826893653222496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09834389873821386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9838632762457524, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.37966419130966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20038773388953662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.77350357584332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2135979806600194, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30632629482192586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5041970707953083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.524168316026458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5231614930651185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6763720748190367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.577019197413225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7337595311606937, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44854741916817986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.532589675477885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.091398998244471, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0326862584190355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30073884763325326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3990861835538414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.206987881896122, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5495754062559676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17196442057463446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.366818775520549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.547273295950323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4477622901648402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.090655535382383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6929039001359686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42797557886375726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2515931442968866, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5495754062559676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.567050941029622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2669332883395403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.547273295950323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2315885487142204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5826893653222496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09834389873821386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0712046539395006, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.347377059786543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5091029743534166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20379936469581494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37591446217663027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2732443917955725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0865425592512246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3777675934049003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23877945310947157, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3702134222003971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5410712146522798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22173770858566053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7484308052091052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3753473191600358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8144966431378019, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23877945310947157, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3048903178480207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25973632000959657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5410712146522798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2023449984481274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.29223757385769855, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7484308052091052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7670503186783413, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44854741916817986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0032688458883060045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.532589675477885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2669332883395403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21149835144686924, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30073884763325326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5826893653222496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35730670615017424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7713984638260605, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2734876638884778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7041310655225562, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.9402171291621055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7447790118008881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3990861835538414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6929039001359686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21310211429303139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1715105861786481, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8500931209752027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48082120270504525, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37113166989143326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4451588230672213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5336302442067722, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9913999334262393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5153565630480182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3990861835538414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6929039001359686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2599030040311288, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7029431138171265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.262866929127272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.058140350648154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03410614304326909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6763720748190367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2357039875583828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0865425592512246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07981643113621767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9866860597550433, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1721810656389315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5495754062559676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0664532386838355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.366818775520549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.547273295950323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9355766110046756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.090655535382383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06849334170939836, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42797557886375726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.453411548821091, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.05420997522985782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.37966419130966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6877772536063165, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5765584571940152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.568740642456432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.197077386137542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3990861835538414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42502111161105127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5410712146522798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8753601760592464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10992951284777393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3990861835538414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6929039001359686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11970005192363364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.524168316026458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6763720748190367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2732443917955725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0865425592512246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42797557886375726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4219124018403887, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.347377059786543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2249586479588013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5410712146522798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2023449984481274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.577019197413225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.209946864431645, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44854741916817986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1456695984538214, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2023449984481274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30073884763325326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5296210767020659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44718386101726704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31338270110071026, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.347377059786543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0663845183682805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7831401466264989, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.547273295950323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.939485716430743, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5799460435863272, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9193890067516473, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.37966419130966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3985875820897927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8628734999561375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.37966419130966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2023449984481274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18108985357018653, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37675079121128097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8694359510365411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.197077386137542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7447790118008881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.037756493569743865, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3990861835538414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6929039001359686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9226877898052626, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07462284439279598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4291338374085294, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.366818775520549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.785023004865369, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11244438648911471, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7197119833063217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6929039001359686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3983775272191592, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.866973508758058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.197077386137542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0527479355437657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39975984558860767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3990861835538414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6929039001359686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15715201400427725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2612021731814775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.90137186554229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1456695984538214, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2023449984481274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08671907737488334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.577019197413225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7670503186783413, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44854741916817986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.848482206734925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.930123837897262, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16647205424879846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5826893653222496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34073446803804097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.464801751943791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.182001311671301, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3626367292262547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.37966419130966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37113166989143326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.395864500412975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.703169936603479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1456695984538214, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2023449984481274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.577019197413225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7600113824542425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.885027017858046, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4325245270029203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11970005192363364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3070238027981431, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.24471446226979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4786055766698514, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0865425592512246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42797557886375726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23877945310947157, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44854741916817986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5495754062559676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6846797936110827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.366818775520549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2315885487142204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3425654072645341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6929039001359686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42797557886375726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.019816473408204, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1680632794731172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0048663677340457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.347377059786543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6445220724889151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.336488623898824, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2023449984481274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08671907737488334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.577019197413225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6513873397210843, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3970781542553063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.197077386137542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7447790118008881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3990861835538414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.903241520335608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.026896550594047886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2669332883395403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7447790118008881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.019348086116936336, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5826893653222496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.41768527308387815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5265427603914083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.05420997522985782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0757027988332886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.930123837897262, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08671907737488334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8846859356359438, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524257827842861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6928064636228546, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5079096194357735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6673648553240485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2346579895385759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3990861835538414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2963918837650997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6062214786312166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.0096123255588383, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6124996163863616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.002352076710345933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0221933902795515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.830385902150903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0558355663770462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1906272580504162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1640167379939212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7882926618482007, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.057138262083739566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25840717922139317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18055924168378934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2902816949744897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2307555429637214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2346579895385759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.981812222977745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3722309548241607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6105700669095486, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.264712314391511, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.866479514649225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.002352076710345933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9422773832324245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0221933902795515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38166433314094683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4120326685192044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7882926618482007, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.026268343919060577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.014221778161618681, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2963681891347263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2346579895385759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6127534707869613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9467474517466743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7882926618482007, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9421046380915952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0210996328679962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2655972204999606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2963681891347263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.005319869775714303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.26170131829841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2599030040311288, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.866479514649225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7641585377218095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0221933902795515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38166433314094683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4120326685192044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7882926618482007, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.026268343919060577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7582285655252721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2655972204999606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2963681891347263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6230659775147211, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9998893736333683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45557351480776875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2863538564899475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.865927072810748, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02741281943750129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8026435308489348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6485552431019483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1377493200715696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5743126531414648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9734555665981275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2599030040311288, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.018681148825684946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05841654866773595, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.11977846596044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0221933902795515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7366929812585723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13990423322715345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2058873581242264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2846799773226154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.829729094357621, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3332726963816255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7582285655252721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2655972204999606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2963681891347263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7366929812585723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4483906767476085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2058873581242264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8723686079465789, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2599030040311288, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44854741916817986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4808999896670793, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3016261825141457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0221933902795515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1912251367985252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2621249129762364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7149736651355668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1350511632355209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.276248165003146, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8883272363812513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.014221778161618681, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2433567867291302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.330834294105511, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2621249129762364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0784918859425545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.352674464841296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06917005267969313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7882926618482007, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3161513342046436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7582285655252721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2963681891347263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7366929812585723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45225413974402684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2863538564899475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2599030040311288, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0714706768515838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5612202881476167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2655972204999606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1507624343630534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7366929812585723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.003228501554462637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2058873581242264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5458881974717902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7774102656009156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4378742515365754, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.026268343919060577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.014221778161618681, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2963681891347263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1912251367985252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1026042564068908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3561468094005769, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2531445988626988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7882926618482007, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.026268343919060577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24275414796363767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3016261825141457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3614835269700802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9806370182746398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2863538564899475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6093380709739338, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8201663644932722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8979351085395462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2655972204999606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1507624343630534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.105235973545307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25652483518685126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.145771792030601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5458881974717902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2863538564899475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7065540300887734, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5401835182532566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9297969846585914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3016261825141457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4581565740088047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2346579895385759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.090655535382383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8448028237926288, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2863538564899475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5665856212023574, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9135776484898646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08963065608975296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0221933902795515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11130671302357897, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.090655535382383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5458881974717902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4120326685192044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3435894969135804, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44854741916817986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5149564780232582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2433567867291302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8626369111766061, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3561468094005769, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0826543041698078, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1350511632355209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.103247676353315, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.026268343919060577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38767808487457256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.515707381726784, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404992526280884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.813052266411879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3990861835538414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44009152116308575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6062214786312166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.0096123255588383, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2029832860487233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.014221778161618681, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7745005992984972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.720597781189051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.099328784752712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2858340377041314, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5743126531414648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5458881974717902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6793825869370822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7882926618482007, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3448111797893678, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2669499002582535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.420945691174907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0221933902795515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8360968084083116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2346579895385759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3990861835538414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8448028237926288, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9944446240446198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5424485471126486, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.057138262083739566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.006588991566609859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2902816949744897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2638175023109202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2346579895385759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0144696190698983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9772901618501725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.264712314391511, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44854741916817986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5149564780232582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2433567867291302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1912251367985252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2621249129762364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3561468094005769, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1350511632355209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.103247676353315, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2735746081131465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6836054117321785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.855027090660825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2963681891347263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0039333892880737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2058873581242264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4120326685192044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0723478483689621, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.026268343919060577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.014221778161618681, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.056928880276483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.515707381726784, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2346579895385759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.26170131829841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07766698719963538, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.026268343919060577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7531744874781792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2655972204999606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2963681891347263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7366929812585723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2346579895385759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.090655535382383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3355556774289314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3448292279206893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.125262727070261, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.057138262083739566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4508082138982865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2902816949744897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.704896604060177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2346579895385759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8483447697062192, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81390126357112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.264712314391511, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.866479514649225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.002352076710345933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0221933902795515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38166433314094683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8303998884625047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4120326685192044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7882926618482007, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.633890769684631, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7582285655252721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1617310509461634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2963681891347263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3409779457760655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2863538564899475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1365985702113246, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8201663644932722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7582285655252721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.262458752554746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5246283530707561, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7366929812585723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2058873581242264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5470713454431319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8192684700643653, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.792567512443509, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.002352076710345933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1507624343630534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11130671302357897, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9747669403288466, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5458881974717902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8904009709417462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2056635794615647, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.026268343919060577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3387706572235407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4628296631550985, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0221933902795515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9783372050852683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2346579895385759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.090655535382383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5833507638137663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2863538564899475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4655668163038524, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.057138262083739566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4508082138982865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4046581236851385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.704896604060177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2346579895385759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0144696190698983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21418095169578766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9772901618501725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8853577671475346, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8861919725019077, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9155044416876851, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2655972204999606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5479041636496729, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.538200130417133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09557963672025642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2058873581242264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1764906140773488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9355057216421194, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8363894728029322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1425874407026093, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2655972204999606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2963681891347263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.704896604060177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2538762140077523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2058873581242264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4480433568839196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.380375775579907, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.264712314391511, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.866479514649225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.014221778161618681, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.496434254938248, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45439379212185904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38166433314094683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6014428118070867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5458881974717902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7774102656009156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3035516585805822, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44854741916817986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5149564780232582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2433567867291302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1912251367985252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11130671302357897, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.090655535382383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6286459151907637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1350511632355209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.103247676353315, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4148369604263474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7582285655252721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2655972204999606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2963681891347263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7366929812585723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.452023196005588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2863538564899475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2599030040311288, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0714706768515838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7582285655252721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2655972204999606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2963681891347263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7366929812585723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06556402690207941, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3252793442324826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2863538564899475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7882926618482007, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2339583408631315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.543748845734619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2433567867291302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1912251367985252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2621249129762364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24494210168884703, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6284317192743724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1220322437708403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.103247676353315, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6033658508979619, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7582285655252721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.056928880276483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2963681891347263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13551479520312593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2058873581242264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2863538564899475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07766698719963538, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.057138262083739566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4508082138982865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2902816949744897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9042053179412186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2346579895385759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0144696190698983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22409195650823976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.264712314391511, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8201663644932722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7582285655252721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5479041636496729, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40188142472640265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1132833384705827, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.090655535382383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2863538564899475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.174411028653741, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0714706768515838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.014221778161618681, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1507624343630534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11130671302357897, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.090655535382383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5458881974717902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7774102656009156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7882926618482007, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.057138262083739566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.682375972717554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.802659183854472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2902816949744897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2301979131280922, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0144696190698983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2929166196077901, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1163662149881441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9812469208894226, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.866479514649225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5975996662237171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.056928880276483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0221933902795515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19091760371976724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8656237533328928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.11551935647517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.26170131829841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9157329199917367, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.014530379378799065, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7582285655252721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6998145580495754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2395098537709992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4531707793981872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6181434281794764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6114549866029007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9812469208894226, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44854741916817986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4508082138982865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2902816949744897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0933518362030545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2621249129762364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3561468094005769, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03976910238070963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6970875129892875, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09868019319994722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.002339763705636322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1079480492654343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5557257635300084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0467124791423696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2346579895385759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2058873581242264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5698651683314185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9772901618501725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2599030040311288, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.026268343919060577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.014221778161618681, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.635546005028103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5479041636496729, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.689650432057679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6846547011133385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.634697519430806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5157045085640377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2863538564899475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9812469208894226, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 2
    created: 0
    members: [9900, 9902, 9903, 9905, 9906, 9907, 9908, 9909, 9911, 9912, 9913, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9936, 9937, 9938, 9939, 9941, 9942, 9943, 9944, 9945, 9946, 9979, 9984, 9986, 9990, 9999]
    representative:
      id: 9829
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6531651376507355, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9240147538496196, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7831240637563508, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.1456695984538214, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6943325408914904, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.30073884763325326, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.1969173961341824, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.1003366358508328, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.3840090291259748, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.9464952956765254, enabled: true}
  - id: 41
    best_fitness: 10
    last_improved: 88
    created: 88
    members: [9901, 9914, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9980, 9981, 9982, 9983, 9985, 9987, 9988, 9989, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998]
    representative:
      id: 9895
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8201663644932722, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7582285655252721, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.2655972204999606, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2963681891347263, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.7366929812585723, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2040243746141968, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.2058873581242264, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6542957555674582, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2863538564899475, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.2599030040311288, enabled: true}
  - id: 46
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9904, 9910, 9915, 9927, 9935, 9940]
    representative:
      id: 9904
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.4917014277942022, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.11970005192363364, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.0722627879384032, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.524168316026458, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.0160364783739264, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6763720748190367, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2732443917955725, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0865425592512246, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.20785004996168668, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8226686590120987, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 270
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.05185903155576965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1984728790716013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47867079891825615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11146429138599022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8158926752874283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6546373566970092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7490945635972295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09569883096438758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8044944701128085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29811270093073294, enabled: true}
history:
  - [0, 4.873992413111166, 0.10678396863275406, 0.6197969342562468, 0, 97, 1, 6, 10, 0]
  - [1, 4.873992413111166, 0.09933591248095887, 0.5262839714228373, 0, 100, 1, 6, 10, 0]
  - [2, 10, 0.4067068652888966, 1.2682867105662627, 0, 270, 1, 6, 10, 0]
  - [3, 10, 1.1254929113718461, 2.1360568398946977, 0, 300, 1, 6, 10, 0]
  - [4, 10, 1.504115128605517, 2.43732589945242, 0, 400, 1, 6, 10, 0]
  - [5, 10, 1.9522915730856867, 2.755392288093351, 0, 500, 1, 6, 10, 0]
  - [6, 10, 1.8020575761287443, 2.357452739914805, 0, 600, 1, 6, 10, 0]
  - [7, 10, 2.1454570689337897, 2.6658073085907072, 0, 700, 1, 6, 10, 0]
  - [8, 10, 2.276603028043173, 2.5221303753650197, 0, 800, 1, 6, 10, 0]
  - [9, 10, 2.337673663789131, 2.9942527586610574, 0, 900, 1, 6, 10, 0]
  - [10, 10, 2.5495264264244066, 2.937712825270903, 0, 1000, 2, 6, 10, 0]
  - [11, 10, 2.3172495106921374, 2.733493731628726, 0, 1100, 1, 6, 10, 0]
  - [12, 10, 1.9902817440674272, 2.632141288525758, 0, 1200, 2, 6, 10, 0]
  - [13, 10, 1.9469676556787683, 2.3179299006533878, 0, 1300, 2, 6, 10, 0]
  - [14, 10, 2.2937435920036284, 2.4007814373229133, 0, 1400, 2, 6, 10, 0]
  - [15, 10, 2.2605755477124045, 2.1588859239965545, 0, 1500, 2, 6, 10.01, 0.01]
  - [16, 10, 2.5452909133664146, 2.845922337425091, 0, 1600, 2, 6, 10, 0]
  - [17, 10, 2.218653974043672, 3.0013262882275145, 0, 1700, 3, 6, 10, 0]
  - [18, 10, 2.3106317877432283, 2.538190306682684, 0, 1800, 2, 6, 10, 0]
  - [19, 10, 2.257124892716692, 2.5158547594010137, 0, 1900, 2, 6, 10, 0]
  - [20, 10, 2.1876648055806367, 2.4513725257873316, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 2.130180028878426, 2.2158284802055923, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 2.118398999759936, 2.287389690233668, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 2.5910550606414886, 2.7854187772094865, 0, 2300, 2, 6, 10.01, 0.01]
  - [24, 10, 2.435472742207899, 2.5874826407432483, 0, 2400, 2, 6, 10, 0]
  - [25, 10, 2.272841471673763, 2.5455527996935974, 0, 2500, 1, 6, 10.01, 0.01]
  - [26, 10, 2.278196251535173, 2.6218873636065902, 0, 2600, 2, 6, 10, 0]
  - [27, 10, 2.9686343826005075, 3.1278097344763562, 0, 2700, 1, 6, 10.01, 0.01]
  - [28, 10, 1.884467209620987, 2.459282265901894, 0, 2800, 2, 6, 10, 0.03]
  - [29, 10, 2.2132392900812565, 2.467987242426413, 0, 2900, 2, 6, 9.92, 0.03]
  - [30, 10, 1.9790945874254084, 2.5328773737867687, 0, 3000, 3, 6, 10.05, 0.1]
  - [31, 10, 2.3258958426176166, 2.738255494407493, 0, 3100, 2, 6, 9.3, 0.02]
  - [32, 10, 2.1133506789086587, 2.4519577347456925, 0, 3200, 2, 6, 9.56, 0.01]
  - [33, 10, 2.2084288685709654, 2.694223847660785, 0, 3300, 2, 6, 9.8, 0]
  - [34, 10, 2.2472228711371325, 2.7524836597223663, 0, 3400, 3, 6, 9.68, 0]
  - [35, 10, 2.678048179596118, 2.676828480804188, 0, 3500, 2, 6, 9.9, 0]
  - [36, 10, 2.320555392174585, 2.531191583300993, 0, 3600, 2, 6, 10, 0]
  - [37, 10, 2.493593090891456, 3.121024664027539, 0, 3701, 2, 6, 10, 0]
  - [38, 10, 2.9998443430734345, 3.1134895264065556, 0, 3800, 3, 6, 10, 0]
  - [39, 10, 1.9438751987579508, 2.8309718270716373, 0, 3900, 2, 6, 10, 0]
  - [40, 10, 1.3984721409071557, 2.4011818966066083, 0, 4000, 2, 6, 10, 0]
  - [41, 10, 1.9444033307552275, 2.415377381752942, 0, 4100, 2, 6, 10, 0]
  - [42, 10, 1.940405666255992, 2.488642734222686, 0, 4200, 2, 6, 10, 0]
  - [43, 10, 2.563662398493145, 2.8097940136948805, 0, 4300, 2, 6, 10, 0]
  - [44, 10, 2.3324043857502597, 2.6492041272383338, 0, 4400, 2, 6, 10, 0]
  - [45, 10, 2.2697405768974748, 2.7768884636770585, 0, 4500, 3, 6, 10, 0]
  - [46, 10, 2.381932985004632, 2.8789715658305806, 0, 4600, 2, 6, 10, 0]
  - [47, 10, 2.4515884939865735, 3.215469929648619, 0, 4700, 3, 6, 10, 0]
  - [48, 10, 2.257546251380109, 2.8289288310774623, 0, 4800, 3, 6, 10.01, 0.01]
  - [49, 10, 1.7442553848617277, 2.503433634967773, 0, 4900, 3, 6, 10, 0]
  - [50, 10, 2.079271229604796, 2.5589321533315266, 0, 5000, 3, 6, 10, 0]
  - [51, 10, 1.8269962527398615, 2.668211387076292, 0, 5100, 3, 6, 10, 0]
  - [52, 10, 2.5028932458809994, 3.1420071048081635, 0, 5200, 3, 6, 10, 0]
  - [53, 10, 2.582910327280102, 2.8963368150168947, 0, 5300, 3, 6, 10, 0]
  - [54, 10, 2.5429249269538987, 3.0963120858832927, 0, 5400, 3, 6, 10, 0]
  - [55, 10, 2.9857229612823977, 3.1975810961665383, 0, 5500, 4, 6, 10, 0]
  - [56, 10, 2.882952088946392, 3.098708778979516, 0, 5600, 5, 6, 10, 0]
  - [57, 10, 2.8266862254768177, 3.1053244606988804, 0, 5700, 5, 6, 10, 0]
  - [58, 10, 2.9227545990475328, 3.1668398182497657, 0, 5800, 7, 6, 10, 0]
  - [59, 10, 2.5319195291888748, 2.6227180171466804, 0, 5900, 7, 6, 10, 0]
  - [60, 10, 2.6776955682651375, 2.9882857751371326, 0, 6000, 6, 6, 10, 0]
  - [61, 10, 2.9692340844397394, 3.2240579477132423, 0, 6100, 6, 6, 10, 0]
  - [62, 10, 2.3105014849565446, 2.6247156776998763, 0, 6200, 5, 6, 10, 0]
  - [63, 10, 2.959315551567825, 2.787263982958327, 0, 6300, 5, 6, 10, 0]
  - [64, 10, 2.7067649643557146, 2.766309283152244, 0, 6400, 5, 6, 10, 0]
  - [65, 10, 2.741377576193528, 3.00798641587831, 0, 6500, 6, 6, 10.01, 0.01]
  - [66, 10, 2.5151264060672123, 3.0528788815082053, 0, 6600, 5, 6, 10, 0]
  - [67, 10, 2.811680011507487, 2.745700122687262, 0, 6700, 4, 6, 10, 0]
  - [68, 10, 2.82878447592432, 2.965827007039456, 0, 6800, 3, 6, 10, 0]
  - [69, 10, 3.2194076103509177, 2.763491831644114, 0, 6900, 5, 6, 10, 0]
  - [70, 10, 2.6176696531697172, 3.000212210773565, 0, 7000, 4, 6, 10, 0]
  - [71, 10, 2.2067950102200147, 2.8294994269580815, 0, 7100, 5, 6, 10.01, 0.01]
  - [72, 10, 2.790978120112611, 2.723278336482503, 0, 7200, 3, 6, 10.01, 0.01]
  - [73, 10, 2.807079082468415, 2.91523457356018, 0, 7300, 4, 6, 10, 0]
  - [74, 10, 2.428123597818931, 2.964144183264005, 0, 7400, 3, 6, 10, 0]
  - [75, 10, 3.0830303529605967, 3.150172279732302, 0, 7500, 3, 6, 10, 0]
  - [76, 10, 2.972804824597047, 3.2412004406805766, 0, 7600, 3, 6, 10, 0]
  - [77, 10, 3.3621257102604587, 3.3867262617538025, 0, 7700, 3, 6, 10, 0]
  - [78, 10, 3.173342874346562, 3.32631719680464, 0, 7800, 4, 6, 10, 0]
  - [79, 10, 3.3897176486797815, 3.059194170832458, 0, 7900, 3, 6, 10, 0]
  - [80, 10, 3.2775794124470137, 3.3874258033406384, 0, 8000, 4, 6, 10, 0]
  - [81, 10, 2.8235909314107817, 3.3086138774016987, 0, 8100, 5, 6, 10, 0]
  - [82, 10, 2.978892934442088, 3.4448371656085373, 0, 8200, 3, 6, 10, 0]
  - [83, 10, 3.137813912253274, 3.3279569171850065, 0, 8300, 5, 6, 10, 0]
  - [84, 10, 3.0761816466112153, 3.3427586910019547, 0, 8400, 4, 6, 10, 0]
  - [85, 10, 2.7602529822128554, 3.0231701766137196, 0, 8500, 3, 6, 10, 0]
  - [86, 10, 3.195142141868955, 3.422669204597702, 0, 8600, 2, 6, 10, 0]
  - [87, 10, 2.0331485965563285, 2.535583775470936, 0, 8700, 2, 6, 10, 0]
  - [88, 10, 2.5752209349683564, 3.025132050169659, 0, 8800, 2, 6, 10, 0]
  - [89, 10, 3.5768897997590097, 3.2696683130868736, 0, 8900, 2, 6, 10.01, 0.01]
  - [90, 10, 2.6340102715186386, 2.603567787518068, 0, 9000, 2, 6, 10, 0]
  - [91, 10, 2.467198796931435, 2.307139484455846, 0, 9100, 3, 6, 10, 0]
  - [92, 10, 2.571821006484868, 2.8018137989259695, 0, 9200, 3, 6, 10, 0]
  - [93, 10, 2.4791442662566947, 2.876592349672926, 0, 9300, 2, 6, 10, 0]
  - [94, 10, 2.489310086624683, 2.806823919579137, 0, 9400, 4, 6, 10.01, 0.01]
  - [95, 10, 1.8803790423684361, 2.356639247893799, 0, 9500, 4, 6, 10, 0]
  - [96, 10, 1.5972501102506345, 2.206438500677096, 0, 9623, 4, 6, 10, 0]
  - [97, 10, 2.446036711386335, 2.7390978650834077, 0, 9742, 3, 6, 10, 0]
  - [98, 10, 2.1029445831862406, 2.3092791104382235, 0, 9800, 2, 6, 10, 0]
# checksum fnv1a64 f6eeeabf573484c3
