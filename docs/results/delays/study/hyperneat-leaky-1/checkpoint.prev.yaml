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

rng: 10472327925303053581 13263065183564400486 1122350238122583536 17916498062456779957 6829165112739837603 13190747205072802155 12321075102666487761 7561082312405035214 3588279841899651418 5642433925803825937 8718348070923232998 15299917014667406806 14939091881026035731 3981651572442608124 16725915706891489060 2877756789573771209 16808877288253711034 5105743835123900669 6288891680399897501 7093015091219598289 5620079524042125555 6224259589949073735 14802279399650964202 5784238097896927767 5635186675116134735 7235411723189045205 2606833980531221654 15251236380569490083 3897243405941773516 14495707053198736707 7095001577423091854 5035723225321239233 6937648889230587315 12613396236867711242 3637438524578046171 7020114081799661851 15655224450787686599 13640675379617523834 1536971037030366869 6336802553639432783 3425767899592528193 1096895769839528767 10491462240980870973 13739058221143956171 12210542203593807073 2566858489552871374 4272865105324147665 10677730105678745689 1074204645730634639 14931280713760224557 17051311914833050632 2082686599825505729 2155747337487045774 16925523836078861778 4743975820548014282 5873524335437132570 8819623370539983978 10529042461059179707 1271588833916934503 3182271556296018075 7338135918506405997 12551478238110757175 451985163927701615 2776454316839207008 2568268833609730743 13002003593281001856 5197796458333156559 13725083374506419884 14174522538257627315 14346979595197054053 7296416360309209091 7872622795998214124 2978064152884684020 16887148447950357119 14430757540929573345 10634308391357376360 7804911347627810830 8617892636670576957 8509928231499123236 6150198837389637736 9380446277239973496 7545960583847201267 4971140175645666140 13886000408687291472 11879914750618852885 1887748025854146378 15762742822012464973 3620021533013053955 1433657670141225641 4920237185812118377 13764238204905487619 3574065974443019346 15891366012257374974 1317887379957954533 14174259397277932580 7884459560661249483 10325253303172271100 17901855272329849299 11639269924606224588 13550181753087163573 2986509674924720984 11975436572098977621 727903020080812849 4611870761955423820 18207542050657012799 5924331626679770287 325506334127574435 11785581877150796158 7096820698814439790 669706968598227210 10309667913448859865 11907939873962468035 15222646423385140129 1966616933633243755 629657940407082062 11041693360713744324 5238559468004909377 16384804455836001894 14193090704129390409 9418431778480814313 5435912651348000855 11064967201775647395 9902111120443674544 11833004666867992896 2322629288128974264 1168475228077143145 12647008153700562632 3871309890495113560 4622510738115491714 18020282029496174463 2609118033303029407 1275894177117379438 15012092430555546277 5657475941636443574 7587448640825904647 970825310443594778 17068267770444843897 12994715669270952111 12015997067370759370 11101534949071483694 3599289828771759064 14091182482880665422 8913940871461848686 5445208801114082420 1072074928869504403 3568659314094174042 12927775274885522360 3874117900668738697 12821609247237345867 3553414340027855313 300427002702962502 8345703965727562807 8043851444097958887 10827113835686743123 785093521632883037 14599259926773578785 40068327450005433 14545860681941836827 4431197499620276302 7953756741964808766 18059495625679249399 11792507776522144010 5362962896304733033 15786975426867951382 8632044124532470750 15453361823097314476 4890611199325404864 11350657528928583001 15871975473835651591 4240110838743552312 12985533272359175927 17266326586074069174 13146773441150347394 2644002061265521095 2800279659790100964 12552036251915227016 10386896403040565034 12918044365070358450 6217255009738594978 13900711644257992208 1440927132981343015 2209835321970231534 15568596500121405939 1357695242230663803 15559090021867903750 10731418229633727762 2486358416666732993 4263520462562406086 13358945024958817759 4503999948889804402 5116243616490727122 7836332511422134126 6306494976570487095 9041269271166028313 2666966587782116206 10797800588600593971 745965765858022117 14405123708173503202 14505869158396233970 4944838680158973635 4562753581052542210 4623387087499220877 16471934978301683646 1787241834114815262 12131592161190307635 2246535894918679490 17351279546842452283 1532207571954261949 9198266760046060801 9360076332768734009 7961045099537318919 10214582929680133126 17187677330736204380 10534165312413101288 1669456816348726979 4673337059162909917 14345084961412470831 16681869575723970443 13969155029442642390 16768274482559544534 16244709700394671552 13133896426793230953 15124799301710321181 2833723906508254506 15909443741514804006 11511831261408533951 5535124325255501384 15253190192565161210 10689554192424382409 6745570900035079176 8976190423286499724 16113500777007061842 12004651116457726471 12073270456436576444 13894724069303564033 18442131700356653467 13600012666770239451 15734647043303474130 12753105008536941170 4116602034875154842 13401497306240878598 8169107508918773855 8940539321746508567 9023245925597810262 16782154356795892001 12564707920954268383 15809250852005895639 2091314026076449570 1124357790795644896 11850504864786084378 13399008566346398300 12486286897756103707 3396684382891268674 7035246157932813851 6345080209183251851 2019089325010461712 14355144415114309936 3830061892581838225 14971957619144732198 12434412702475428427 5159800255853619555 7845641415761559606 9914769679479982726 11223834842872000506 15135102973796103175 2811338722910437500 12483155001431826499 2626613378910563826 3147031378418810302 9735829535708320528 12262246289871007325 6053658390154307243 5799998001995020293 5833979874581496432 7141724625139512482 9068270347153617636 8066495901323824984 12639387181389419119 5050476857501405013 6998941869614906662 4944703503872505001 8055848890468055189 14133590695986225271 6489051008490587734 2274390785344169040 17430445719264804520 6420908726375086848 9179435531994922266 2853940471330859067 17285721638356652932 953866623654400680 17264435441339308071 14816255277442232295 5218096768818530955 13684050712815551711 8507930624727674096 13060978408692996420 16756566053150606506 17246461908096803398 6380082793743112577 14146708447993350671 2405073795811036013 5451962636587495256 7714801188329484494 8797895438716189148 8470447651365363222 9275619867941488482 14834462222675224841 3423608069729792480 10232467036722891338 8867541048028639882 2901819261901267790 223
next_genome_id: 10000
next_species_id: 27
threshold: 6
innovations:
  next_node: 11
  next_innovation: 18
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [1, 5, 1], [1, 6, 6], [1, 7, 10], [2, 5, 2], [2, 6, 7], [2, 9, 14], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [4, 10, 16], [7, 5, 11], [8, 6, 13], [9, 6, 15], [10, 6, 17]]
  splits: [[0, 6, 8], [1, 5, 7], [2, 6, 9], [4, 6, 10]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134042094685224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45837693776867783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.317837494546522, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3578915908236415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9128060854398146, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2700632269211982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.546071902470517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2375529465236106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6079918927850159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.485202127042257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.190245083295091, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3663777996832807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.974346181754972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7958366610660432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5090287821359167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.231130661088117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.239286311696159, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.523517763007117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.094577870562795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.219101702941989, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07418141481068552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047939041867094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.72458367907595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48907082207182717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6116920333922673, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11204867478491004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.584346353913945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7125862354200938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05616510745068258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.867452110825615, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1651424011291507, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2700632269211982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15789054887832044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5189701391316675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4022132687489153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7070763071772943, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.545267275731971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.1045054834198975, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.523517763007117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.098013711363068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16387885081272724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9128060854398146, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2800788050295338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.146630038584224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.489768592282165, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.072395572731246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.231130661088117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3019485346251614, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4221456688040635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.106822534845991, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5825527854240609, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5381358548386763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20992098479106885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.231130661088117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6205668370580562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.218144119739868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9268214252086011, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2797746956926255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9128060854398146, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.108934047955574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0647408628651114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7470409021276369, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16387885081272724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7817096720754653, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.416207832964061, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4221456688040635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.849215828620057, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.457485949356596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.796289244331744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4311507331996407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7392733116636492, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4259019390448585, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.83795670966359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4221456688040635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.801553605623817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4327208765793191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7789405319449947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3907024441804483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.442519764380684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2108114367215076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.716807610862789, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8458023039461167, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9678984696745772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.801553605623817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7789405319449947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27730348574798935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.545267275731971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.218793330021268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9592028692064396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2763916038396474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.94876362196722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17859572917574304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7688875028420018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.199653698115718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.9025403838303774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5090287821359167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08332796950046584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.369972735508147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8458023039461167, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7336882447694131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.199653698115718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2044922392773225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2455051296102788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5090287821359167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5843007134166474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.369972735508147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8458023039461167, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3148661471567864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.801553605623817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.498322112420331, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4493844231894712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6311515652568133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16553939661465783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.545267275731971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6705490593367145, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7114564135405685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.138603691984445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.098013711363068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02498474113361218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2122608836155875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7745731211747275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7900129923426826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.976025339599281, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7114564135405685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.490565114363787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5637069639786714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7958366610660432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.817052383297226, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48907082207182717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2906233452542173, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4221456688040635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.457485949356596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4311507331996407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4425910626956373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48907082207182717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.906105144705566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2943990316455025, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7114564135405685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.138603691984445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.094577870562795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.098013711363068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16921218923700115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3221901751782164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48907082207182717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.50014817456368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2906233452542173, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1184871748928815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9592028692064396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5090287821359167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17859572917574304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2700632269211982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.523517763007117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.094577870562795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7958366610660432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.005975828244115494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8143440795544421, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4906891736098404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42313433248286125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.231130661088117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.239286311696159, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7114564135405685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.077038628296986, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3320074447810566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.098013711363068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.008699474326698306, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047939041867094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4169955309601565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.8820460996176456, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.523517763007117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.094577870562795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.90532328877683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2726747127372864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48907082207182717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.760716737370041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6116920333922673, enabled: false}
      - {innovation: 16, source: 4, target: 10, weight: 1, enabled: true}
      - {innovation: 17, source: 10, target: 6, weight: -3.6116920333922673, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.384890117867955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.902071822592441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02312903847437607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3935709399748732, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134042094685224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.885181082422403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8724228080313097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.091522656905814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134042094685224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45837693776867783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.218144119739868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8005957338839502, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9128060854398146, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2700632269211982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.801553605623817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7958366610660432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03211726642789939, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9894031538155631, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4425910626956373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.974383145476977, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2800788050295338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.674154250559578, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.326758596889516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.146834223733656, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8075546356966272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6762288143902135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.726761209507051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.869057706161966, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2700632269211982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.490565114363787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.975513021914733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4236799259097963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29055536283331845, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.638829288663481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6243652983817284, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.231130661088117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.239286311696159, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6415044015907956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.764422779277933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.9306914758808604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17129546603208723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8786963148662589, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5090287821359167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2746033128345659, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.869057706161966, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4221456688040635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.849215828620057, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4425910626956373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17859572917574304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.83795670966359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.764422779277933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.116199903846928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.394334611807705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07418141481068552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6138237026233146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6762288143902135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134042094685224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8624750214587658, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.530195519769167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.6571797456874044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7789405319449947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2463325497329913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36710284918439334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.671619799746201, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.86564369506769, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1184871748928815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.138603691984445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9592028692064396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.654567942423702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07418141481068552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047939041867094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48907082207182717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9678984696745772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.801553605623817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7789405319449947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11025381763050185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27730348574798935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.545267275731971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2700632269211982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.218144119739868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.90532328877683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7306867669325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9128060854398146, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17638965599875545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3578915908236415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20992098479106885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2700632269211982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.490565114363787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1594005690594993, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10954680726193705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9146947040742719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6079918927850159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.139398640976098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.485202127042257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.300280453309884, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4221456688040635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.793561875755041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.457485949356596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4311507331996407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4425910626956373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17859572917574304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7177628712838824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.076244025086706, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1184871748928815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.523517763007117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9592028692064396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.098013711363068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047939041867094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5090287821359167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48907082207182717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.269920002398746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3392123806450222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.713431349585203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7789405319449947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41230316066145567, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27730348574798935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.713521141807628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.25395085982408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.131909961659419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07418141481068552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6044302674825578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134042094685224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6849821219314998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2589433201570888, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.230089019680159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5231762697360174, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5090287821359167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20992098479106885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.626166193880174, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2800788050295338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.865242695481368, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.094577870562795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.098013711363068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5462727845266446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.487083291527391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27730348574798935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7789879376589184, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7789405319449947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07418141481068552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6044302674825578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48907082207182717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8624750214587658, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2800788050295338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.146630038584224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.146834223733656, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6901369512171478, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6079918927850159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25943148426847634, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1111204577482385, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.523517763007117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.098013711363068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3142929151163087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7470409021276369, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4460473894916772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.408809506270766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20891886238240787, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9678984696745772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.801553605623817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.806353085234776, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.9200406182525835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7470409021276369, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16387885081272724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.335766732377907, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2800788050295338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4291591642817054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5090287821359167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17859572917574304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2700632269211982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.764422779277933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.251846042232292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.269261729132972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6079918927850159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8559240974570652, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.869057706161966, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.523517763007117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.098013711363068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3254011216997272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2086656774645013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15851271741438788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.335766732377907, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6726312622948236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.146630038584224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.146834223733656, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7958572257949947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16373085976457324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5250758249951106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.335766732377907, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4221456688040635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.849215828620057, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.483418748979632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7041542423315836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4311507331996407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17859572917574304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2081538910322247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2800788050295338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.199653698115718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5825527854240609, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.072395572731246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.231130661088117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2256827283921243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.146630038584224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07418141481068552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.487047375304172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0320374492449642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.190239858752063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1111204577482385, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1184871748928815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9592028692064396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.895734618876644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5090287821359167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27730348574798935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.545267275731971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.67228934159217, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.523517763007117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.098013711363068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7097932554272981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6848247062222654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27730348574798935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.335766732377907, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6933083468018153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.194551206036663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.457485949356596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.9104287265653332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4311507331996407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5172695495519373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17859572917574304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.83795670966359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6741428469311233, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.918081034150954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.9630718643088856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3925102658318355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.674451005805538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134042094685224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.869057706161966, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.313627383841026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.865242695481368, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6654388539667797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14318314412420063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.366605590974332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4906891736098404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27730348574798935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.748444918533605, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2800788050295338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.075269971086976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.098013711363068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3732719345741934, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0200279858960812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1334107667536553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7730064788666586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.335766732377907, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2700632269211982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.490565114363787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1594005690594993, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7856642802570628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.072395572731246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.485202127042257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7723813154249863, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4601014831937815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3798417460658953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134042094685224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04187794135872913, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7152608132153717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.199653698115718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7958366610660432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5825527854240609, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4158118085316062, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.072395572731246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.231130661088117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1451693609169142, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1184871748928815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.409348236084631, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5691005171107624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2789408926643355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1661719818294332, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.757590713167901, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17859572917574304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1744281981410456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4221456688040635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.801553605623817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8805173831077697, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8303009261417205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4425910626956373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27730348574798935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8458023039461167, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2800788050295338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.865242695481368, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5755737946034767, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7789405319449947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21036802847655972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6050972134020611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.830996385728492, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4221456688040635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.457485949356596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.218144119739868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4311507331996407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9320884733369335, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17859572917574304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.83795670966359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4163544306719107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.6843965602300335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4871368364887183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6560078654669894, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.426174095870447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047939041867094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4906891736098404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48907082207182717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8329295078663357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.239286311696159, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2700632269211982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.490565114363787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.094577870562795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.098013711363068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9760420713406912, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6079918927850159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020154140281120683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.06788115259047, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2700632269211982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.179904488918096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7338481371882228, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0930081033106005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.760716737370041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45837693776867783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.199653698115718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.072395572731246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3689672511963051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9128060854398146, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4221456688040635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.801553605623817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3192478740133926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.97517763732921, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4425910626956373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06488587608638954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.314948853691497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8458023039461167, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07418141481068552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6044302674825578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48907082207182717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8624750214587658, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4221456688040635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.849215828620057, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8805173831077697, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7322238634002394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4425910626956373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4991952169174777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.83795670966359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.098013711363068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5861094319616824, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6044302674825578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.699268349296088, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6285350286062943, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16334084202177968, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.40817728768545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.457485949356596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5873965741670854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4425910626956373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17859572917574304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.83795670966359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.702968864566762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.200775304759136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07418141481068552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6044302674825578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48907082207182717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8624750214587658, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9272731808464125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.002700080751907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.098013711363068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16639300133901058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7470409021276369, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.686609046227915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4616462388245668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8458023039461167, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45183861362330197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.863791392232629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.670070373942453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9128060854398146, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7114564135405685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 7.009822119471034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1594005690594993, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07418141481068552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047939041867094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6079918927850159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2906233452542173, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.307948815908175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134042094685224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6449985319308995, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9678984696745772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.801553605623817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8424022413816454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5639487241445433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2758017320780397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14117524179768162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.545267275731971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8458023039461167, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.590977834198377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 7.291954998913193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9873563947222888, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8003068767422317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.76869473842206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5090287821359167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17859572917574304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.83795670966359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.347533007957686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.186455503209462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4212702877238719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134042094685224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.094493455979886, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2700632269211982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.490565114363787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1594005690594993, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7789405319449947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5353642559409306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4425910626956373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03976460958929094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.485202127042257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.239286311696159, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8562194402617322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0199251134590863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9735086223458294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3578915908236415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134042094685224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.980276422540852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330300196809849, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7336882447694131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.714179981279005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1700622969883354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19064136278903387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5090287821359167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5843007134166474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.369972735508147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8458023039461167, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7114564135405685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.138603691984445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.276107250129347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8211738135957791, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.392196613038582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.760716737370041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2906233452542173, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2700632269211982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.138603691984445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.094577870562795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.098013711363068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07418141481068552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.90532328877683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.609163818149562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09587670053597708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.5095810023951595, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1184871748928815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9592028692064396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07418141481068552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4906891736098404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17859572917574304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.04307306539555, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4221456688040635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.199653698115718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.04791146715288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5825527854240609, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.028588400255236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27730348574798935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.080223768754912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.748444918533605, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2800788050295338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.146630038584224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.396152104561751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.131909961659419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8075546356966272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.781774784666527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134042094685224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2843651042487445, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1423890612300567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.145819898364056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07418141481068552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6044302674825578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3790806070616717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22688803531277857, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.949152522700035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8624750214587658, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4221456688040635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.504721809402998, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4486085144784244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7054945074211068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5825527854240609, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7486547667583049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.072395572731246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.231130661088117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9012612526123567, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2800788050295338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.146630038584224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.92277285616498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.146834223733656, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11488566648207843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8075546356966272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6762288143902135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134042094685224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.869057706161966, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 11
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9881
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.581921143688665, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 6.7016515818699, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.0278349050974094, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.401399209620394, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.09078490065829087, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2486149856130684, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.5090287821359167, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.12009306272835558, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.7203745907141874, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -4.239286311696159, enabled: true}
champion:
  fitness: 10
  generation: 11
  genome:
    id: 1194
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.272618746139762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3239501955694993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31997583061440515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.643920306929849, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3482289188000659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3162728197342164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5470208733131063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2946430364335895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1409079894280515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0377125770136773, enabled: true}
history:
  - [0, 0.8098154000889461, 0.017726615518476648, 0.10425008527113482, 0, 95, 1, 6, 10, 0]
  - [1, 0.8098154000889461, 0.010188224224804487, 0.0824381389182075, 0, 100, 1, 6, 10, 0]
  - [2, 6.43877708454071, 0.08362853829971323, 0.647299379499291, 0, 203, 1, 6, 10, 0]
  - [3, 6.43877708454071, 0.07355800205866254, 0.6419642304682048, 0, 300, 1, 6, 10, 0]
  - [4, 6.43877708454071, 0.13295258913685137, 0.8284048327339386, 0, 400, 1, 6, 10, 0]
  - [5, 6.43877708454071, 0.13372399741027693, 0.7159871589444391, 0, 500, 1, 6, 10, 0]
  - [6, 6.43877708454071, 0.2022664314281517, 0.8300788218906355, 0, 600, 1, 6, 10, 0]
  - [7, 8.495421434158603, 0.4759325809145134, 1.4486717012527712, 0, 710, 1, 6, 10, 0]
  - [8, 8.495421434158603, 0.3681387401362182, 1.3080186824537723, 0, 800, 1, 6, 10, 0]
  - [9, 9.991177697215058, 0.480332140829087, 1.5334463588632812, 0, 930, 1, 6, 10, 0]
  - [10, 9.991177697215058, 0.43631695523013264, 1.5468306944673669, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 0.5503663458997144, 1.6563505428451106, 0, 1194, 1, 6, 10, 0]
  - [12, 10, 0.31250733333392544, 1.3120900923696643, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 0.3763969342540963, 1.361117613570659, 0, 1300, 1, 6, 10, 0]
  - [14, 10, 0.6049697725178848, 1.871668832915743, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 0.6608207032108068, 1.7358081975690982, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 0.48728968943363526, 1.4374056617029736, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 0.6491372063446152, 1.7727158685281417, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 1.3279097482171611, 2.515104061796693, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 0.946559645026272, 2.3069398264232337, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 0.5142584320805675, 1.656061941451395, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 0.8324491341267514, 1.8391184574205695, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 0.897059078381385, 2.0610247892950833, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 0.7149495212039753, 1.9889726090374003, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 0.8125332749134752, 2.024037829486461, 0, 2400, 1, 6, 10.01, 0.01]
  - [25, 10, 0.786649022348718, 1.8410199184630673, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 0.6926191578262876, 1.9216574122227736, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 0.6582821862931668, 1.6599757480855473, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 0.4163784169266894, 1.2723626158540402, 0, 2800, 2, 6, 10, 0]
  - [29, 10, 0.43874633399116286, 1.2739216857644449, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 0.8686813805856721, 2.036439650809855, 0, 3000, 2, 6, 10, 0]
  - [31, 10, 0.6392832524801296, 1.891024783727752, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 0.6243199380466894, 1.634476003122176, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 0.8391853007486816, 1.949926071547472, 0, 3300, 2, 6, 10, 0]
  - [34, 10, 1.4127001524295886, 2.8808843476896304, 0, 3400, 3, 6, 10, 0]
  - [35, 10, 1.0630864619054636, 2.4553422521034185, 0, 3500, 2, 6, 10, 0]
  - [36, 10, 0.8067432011418352, 2.2120902607514137, 0, 3600, 2, 6, 10, 0]
  - [37, 10, 0.4617789773665733, 1.5017970798679283, 0, 3700, 3, 6, 10, 0]
  - [38, 10, 3.3140832193811023, 3.7044978445490138, 0, 3800, 2, 6, 10, 0]
  - [39, 10, 1.9495892430205157, 3.0258149434103125, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 2.364842339357745, 3.380108833827126, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 1.816045324474791, 2.9012634307607152, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 2.300495721196911, 3.21849530227157, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 1.8450963290454476, 3.151416043058249, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 2.8487762202603877, 3.8799386953301163, 0, 4400, 1, 6, 10, 0]
  - [45, 10, 2.8117236595042594, 3.7407224175492884, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 2.171446814359892, 3.600442283956689, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 2.0307761912603928, 3.4572775057335967, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 2.73077641848546, 3.7034647917430097, 0, 4800, 1, 6, 10.01, 0.01]
  - [49, 10, 2.782888062025295, 3.704790816650227, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 2.3896577600626183, 3.7052898945746677, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 2.6668394401905773, 3.7824580086856896, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 2.672601145582704, 4.020918853511282, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 1.8766266815832109, 3.301547020169708, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 2.4906644667348785, 3.7043126707546654, 0, 5400, 2, 6, 10, 0]
  - [55, 10, 2.542387709853281, 3.661572623394015, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 2.714547290910636, 3.9384288833603227, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 2.8174637259530266, 4.037666003738669, 0, 5700, 1, 6, 10, 0]
  - [58, 10, 2.4530438221393656, 3.7612214992201145, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 2.7946268398007588, 4.071541843009548, 0, 5900, 1, 6, 10, 0]
  - [60, 10, 2.612439639019858, 4.0604394383544, 0, 6000, 1, 6, 10.01, 0.01]
  - [61, 10, 2.4681956917921393, 3.8265297650089893, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 2.213668790243639, 3.797102931085651, 0, 6200, 2, 6, 10, 0]
  - [63, 10, 2.5686215302386217, 3.83876646427065, 0, 6300, 1, 6, 10, 0]
  - [64, 10, 2.4586431037986456, 3.822386749090521, 0, 6400, 1, 6, 10.01, 0.01]
  - [65, 10, 3.294786755103009, 4.074967045014244, 0, 6500, 1, 6, 10, 0]
  - [66, 10, 2.133934861860738, 3.580430365174433, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 2.439008005915515, 3.633693086835536, 0, 6700, 1, 6, 10, 0]
  - [68, 10, 1.878490219908795, 3.3715183545507177, 0, 6800, 2, 6, 10, 0]
  - [69, 10, 2.5261368701841556, 3.6368205695044957, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 1.7888872080729745, 3.4231419048580634, 0, 7000, 2, 6, 10, 0]
  - [71, 10, 2.11631121712391, 3.3434858627102515, 0, 7100, 2, 6, 10, 0]
  - [72, 10, 2.426752587036132, 3.7266039700435725, 0, 7200, 2, 6, 10, 0]
  - [73, 10, 2.2986832580399774, 3.6240429081028824, 0, 7300, 2, 6, 10, 0]
  - [74, 10, 1.8757784254558703, 3.3834275947710903, 0, 7400, 3, 6, 10, 0]
  - [75, 10, 2.5008500592757548, 3.9422931873337737, 0, 7500, 3, 6, 10, 0]
  - [76, 10, 1.8609840871960004, 3.6252285026837945, 0, 7600, 3, 6, 10, 0]
  - [77, 10, 2.8827648595105164, 3.87869462515607, 0, 7700, 3, 6, 10, 0]
  - [78, 10, 1.8761095595375719, 3.062413627870096, 0, 7800, 3, 6, 10, 0]
  - [79, 10, 3.1084768211687446, 3.811758515521464, 0, 7900, 2, 6, 10, 0]
  - [80, 10, 3.0608065061245817, 4.133631223112555, 0, 8000, 2, 6, 10, 0]
  - [81, 10, 3.1366544615812098, 4.242865089995782, 0, 8100, 3, 6, 10, 0]
  - [82, 10, 1.767213470143985, 3.1368358780001304, 0, 8200, 4, 6, 10, 0]
  - [83, 10, 2.1533110089948053, 3.6183200354570837, 0, 8300, 3, 6, 10, 0]
  - [84, 10, 2.1281714308760256, 3.5933241367042474, 0, 8400, 3, 6, 10, 0]
  - [85, 10, 2.2228322261671867, 3.5698950052899945, 0, 8500, 3, 6, 10.01, 0.01]
  - [86, 10, 2.3868009145103413, 3.896881711502797, 0, 8600, 2, 6, 10.01, 0.01]
  - [87, 10, 2.7484508022865515, 4.2812995599204555, 0, 8700, 2, 6, 10, 0]
  - [88, 10, 3.138325253028605, 4.2567000959739145, 0, 8800, 2, 6, 10, 0]
  - [89, 10, 2.862256674876983, 4.196376241627682, 0, 8900, 3, 6, 10, 0]
  - [90, 10, 2.644335775569962, 4.0825398380255935, 0, 9000, 3, 6, 10, 0]
  - [91, 10, 3.0367225875917443, 4.101777231862631, 0, 9100, 2, 6, 10, 0]
  - [92, 10, 3.3486778383912155, 4.416776784871011, 0, 9200, 3, 6, 10, 0]
  - [93, 10, 3.291367683871783, 4.329722383700624, 0, 9300, 4, 6, 10, 0]
  - [94, 10, 3.704008889303371, 4.491248016810854, 0, 9400, 3, 6, 10, 0]
  - [95, 10, 2.906477496562745, 4.090805725286849, 0, 9500, 2, 6, 10, 0]
  - [96, 10, 2.96550382366145, 4.0671793449498885, 0, 9600, 2, 6, 10, 0]
  - [97, 10, 3.3426337567380617, 4.3563187482213435, 0, 9700, 2, 6, 10, 0]
  - [98, 10, 3.8555950684836433, 4.506098987336962, 0, 9800, 1, 6, 10, 0]
# checksum fnv1a64 488b19cd955438d0
