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

rng: 1855116257985128538 13181309402849549954 876629600658125815 5221942580816562275 9733612971037684532 13239290151287425770 15240396633170629865 18317176936268456643 16898178356068682135 7354805366573014217 3815364977624035536 14416598776429979874 6444537726419656656 3406742906499456504 1074830694491224717 7933936756259418329 4295970124206744446 4666102639017014797 16759247344166699837 18260457868383283300 13337420855786846207 15992996606747981718 7792545985313995645 7938365966123766765 6356439037059295384 5959718548727139873 12273135369715718354 13070639853966169264 6429732414525592345 9932890998722932089 14581449709972856374 11122736809956221218 8794690105727185636 7216149042550668836 279191856116412664 720595887734886486 11035834729795183347 9558254235871463452 8654140975312532352 9625092810265039269 3110543236647434229 17794659516693704155 5798337230450594642 5224317441531682277 12237588229035340047 10771886284958863055 14241818044934074635 4702841149219676382 4289701667941723854 8689429672382417585 8371682324913140739 7067510339760338100 9984197225285971020 4390393177274536328 14272844784449711295 3917437175930614554 2858879917419119625 4773695600993353091 15842269319858122639 12503672624646322578 7656416859347558369 9113533246851796091 2479874491383557519 15840748352352042019 4906145586762111882 12360720457433258960 11399120279570724978 5747406327802556815 16579652287465595723 9552098695060910739 11385274666798406220 3331306271222100320 18070350524262074098 916803235796984270 17876742688423591292 17987998980809235591 7345432898995576721 2198946405589076683 2371987076293066968 2444081845427208799 11196465783717750176 18098508436307821986 17832408047998059083 2664224473163412344 3287095690059800700 13444493561959772309 4776833651928509157 10032011845087043323 4407152679239182272 8879285223408464213 7801744055893306597 8103825239356625797 12926479593617347159 14253234050934891438 8792100120059915112 4528698711508648043 7277891030436654676 14146356804349040919 8449020621272088326 12420592242694887652 11647745221283491389 10644693008847573188 13428965781477816176 3227430377371129619 10577727971018721754 18344139415490400600 949085435517105370 9544377169772308350 13351703485173525316 11873776999072176007 10604041497406156866 18413986187030188914 10824109001837585621 2981972672916855825 11186913097134316737 16271916789909979978 14878310264054589498 11483826565782612831 2886272626879822140 12523540066911477520 6969208485998864182 12638569832521126939 12149310477302510884 12422730378408956615 10727927509775660099 3832325790101081417 10537783380107450004 2358970271816907962 8799240642735524651 16409627742095720297 1178967558998464478 984986360697201612 16135428074182660790 10742243381138984993 11143257061739332415 6637969639757468201 2529508164770369652 16671737436699655868 9610812775235369764 5617157566996302973 1308215750739248750 6041642839725744700 5257516748217925684 15898660990371494612 4902026328177870415 2737064623143724045 4190747827936775707 13221883447219927472 12000049928494519461 10674464660546853716 7636065564062912494 16173152034334976651 11349603183564493185 1361975740540275746 12094871229251943642 2771444155260699250 9777663285655191860 15003060340090088061 3434819520471278009 6758446825687764134 4934943043650242169 14463750600181013574 6937629148247822041 3340929918739727849 15959263706995098229 13047608767257662224 8380370688832414384 17548254032386912266 4689483426412867011 8240102081938284892 16960573350265439639 9979057234217008128 11191684481279847455 12427062540661599360 329719937675131580 16122387148214598450 2236344803408224360 559218980420837235 10453161598531536695 7685494304635523084 12480423059479776477 9741975514724995690 9927840468099129296 7695552225643103386 13321994420880048775 12836940106477629956 2035864605126799450 14668646841347895948 9000407906558677941 170598781652363469 15447983577915656926 5510833291985285264 16085411889614118952 18359628494467289707 2396909189126693354 9629362422417954131 8313294989108264533 3123432717126045591 2343635994994325337 8653595722797152490 1699139746648309404 962078942539753702 1283872309506999424 11911669646378457601 13911646996531410590 1073228316752974253 2915180556242969437 2414144956162385401 13884591326297936310 13271242979430172555 6146847225561580765 5790062006651674390 16416712278602386059 6572770044735156069 7491735850658758967 3293856319922113247 3065523200878555666 8230392161173237575 8828229455568619773 7265275581987063938 5399838002223506261 383673579162891551 13541986329463398543 6653414561102771681 17875868851043456995 17833423774698646670 9706584793391768806 7081028139810834745 14302695610987169301 14606480220972351392 8664873141672074003 10416362042068077686 13353500881027458391 5767010294722411946 3071212201910470190 13924245378270337296 5822035860807625743 17857288842363384913 7142005894848201953 6177555625350506487 17153004046344254675 11612893491852316624 15238454077073063215 9693094289944810259 6126087748245760040 10512457087695033832 10398049075309825127 7337580006048845494 1921701824540484244 103654192833056783 7251743988767566239 2004613533044960328 15506549579609772609 13086023093245364477 1611522136874226488 14712357451303893997 10203474393701940901 2151822041551532542 13462019729706622061 9967401848430027942 12289241817105019095 1783321459188418140 8836096166974358832 3036560458236705698 11253632331705165408 12307193995390615763 17695439909412601586 12581725631856325545 7419990219255382888 12598644752714191331 15906017581445655874 2799369381913776696 534417105640907248 7848003971084406939 4565931664954641574 16816898166383857553 7211329376050622983 7863071489855887056 14123506414865644345 7719797308415893874 4663454397990595294 2376651121465907031 10420166874856764356 14835328025625081011 8194882686077620730 11106323873427957271 10578748749641644065 2463542784051503377 18154544388541623837 924304204300892318 5000035379898247545 4842342169344675473 12949096952345602109 11340735625805369434 17002808374260545897 2460408821099220048 15803467813190439933 14463358977710760993 17453285458485305438 2545764691940702987 16805312486809850893 8171015582153763027 576531384537302755 5268200736943628115 9728489231730013447 3237261440427336844 7012902138357811845 10153221903126692294 9637382138881787715 7281642554593636749 14311993043914373506 401038064602134111 25
next_genome_id: 10100
next_species_id: 118
threshold: 7.5
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 12, 26], [9, 7, 21], [10, 8, 23], [11, 7, 25], [12, 5, 27], [13, 6, 29]]
  splits: [[0, 7, 11], [2, 8, 10], [3, 6, 13], [3, 7, 9], [4, 5, 12]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8933602302195082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2575048383623784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.839349111765627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3214588217470178, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8873452783784546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.411942321771668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4676363015952194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1720600619356074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4323465495194228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2638008698590712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2964196061966025, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.2828858530263436, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9911283053704113, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04528891012482572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7027194941679027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8933602302195082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2575048383623784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1651183276435242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7757236038054437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4195339441732929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.302913433187968, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6688449969946895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3214588217470178, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8933602302195082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6871197691492683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1852262597151329, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2638008698590712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7704549327863135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2634957880085069, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9717440194074733, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8276355754856979, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.839349111765627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3595050653037417, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7620204344079097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3767135284351748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2575048383623784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19071347844180986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4839070228359801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.38964678995457197, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6858206862620724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.512572840195211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.839349111765627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23734979739003467, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8933602302195082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2575048383623784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8645995603291455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.399455870416964, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3214588217470178, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2982239457946241, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8873452783784546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2575048383623784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4969877052912811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06285608683362934, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5833816932964035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.3804172597844158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3717472340260618, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8933602302195082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2575048383623784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1056352387371666, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7501220654917192, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0169079890153134, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.9092527654119342, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5704851657480463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.839349111765627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.26600740413048485, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.49277854199474086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8946570158235723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2575048383623784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4096611037321413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6718054753801674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6831898638941437, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0782175705928414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7972800262088398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.839349111765627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3214588217470178, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8933602302195082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3459085428070903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.627777179568818, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07737486208330024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.019233872692962062, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1134729006456987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.035005398444457825, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.320347136907233, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.839349111765627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3214588217470178, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9232315668940299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1582070926488646, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8933602302195082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2575048383623784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19337762885466933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6428470604218639, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08834992943582443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.839349111765627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3214588217470178, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6115384191083029, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.411942321771668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5364767839765612, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2638008698590712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19057382165730608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6344338691225841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8687195855878092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5465289760951213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09656111883622953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.3804172597844158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9911283053704113, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4080796426045668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11030912467802201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2575048383623784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.839349111765627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3214588217470178, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7919229920138087, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8933602302195082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.411942321771668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8259815518478486, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18405453652326623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43504188324038706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.796060600562647, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.839349111765627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9911283053704113, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2398031025173428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788642927731492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.89980633784735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.154937765378132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8204141564262296, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2638008698590712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13344803804159888, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4127854514769187, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.3804172597844158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9911283053704113, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2769555724615362, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.113856777413761, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8873452783784546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.411942321771668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2034427814253233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.091787250523773, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5353446476328194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09805420774196463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.839349111765627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9911283053704113, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.911199833960882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5728707145134315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8873452783784546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2575048383623784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.022510183686593938, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5677810399536768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2638008698590712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24675471010422612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6557940048110107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.3804172597844158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1945999293571115, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8387169733911753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8873452783784546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4969065068156449, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5591531806535139, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2638008698590712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.3804172597844158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9911283053704113, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16628588641458963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2575048383623784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6179842442329653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2650539227713467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4665723571873926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9495994576997504, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.3804172597844158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3812654728396866, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8933602302195082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2575048383623784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38080440690673434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11587774556478792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22451317682696237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5799994661872261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.839349111765627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3214588217470178, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3300283628747511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8873452783784546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.482385247046316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7433225975340124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26889927561081933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.6678722772761265, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.839349111765627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9911283053704113, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4941898979488539, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8873452783784546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.56418074806993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0095474225369214, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2638008698590712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1185784760818616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.4298448092443845, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.043393660293009506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0613413859352927, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9911283053704113, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8933602302195082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2575048383623784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40781699882121586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.684131941481783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8510353595735436, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24854089382682165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.476450209723047, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.036997349160533, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.050523312525837805, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7811776624311875, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4959186638161013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.411942321771668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19361093762860976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3292712356283203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2638008698590712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3009122332108771, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.201652854058062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4529473471721243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.3804172597844158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9911283053704113, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0298644206722984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.411942321771668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2913014004802926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14354007543837732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8304152496722786, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2638008698590712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0564853567212484, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7131662329424674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.286284108118599, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8038236944683392, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1684476131879693, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8873452783784546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.411942321771668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8582051704585842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2341690135677021, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2638008698590712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1076987954894328, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4942556839861871, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4951205830577616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.786081639842282, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5609586045998007, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2645995855775253, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4442237035512738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7098122807826104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8873452783784546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.411942321771668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6843043509124074, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2638008698590712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.484665991740316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.767645444839245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.705394069711182, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.3804172597844158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3430477390408353, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6291303362642249, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8933602302195082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3906306391184171, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.666247105303764, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24328271493595888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9611961181698088, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5635599678842835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.839349111765627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3214588217470178, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.136694151657809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.411942321771668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7459474169705307, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1857716523350316, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8174104605279339, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.3804172597844158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9911283053704113, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07179962265806195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8933602302195082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2575048383623784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.739267172873628, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.035854012557837045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7325448860163439, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24282398106152558, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.014162399372465384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5464087297100091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3214588217470178, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0019815804993297, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7530915353221664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.411942321771668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19182114369403747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15330182056181907, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6198929327013372, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2638008698590712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6984334760773974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0730585194785686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41281131917536706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4579987413648559, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8933602302195082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5404922970935113, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31805838673825854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3471323118234426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.987930944855183, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8981807488397443, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8873452783784546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.411942321771668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2638008698590712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.538562799192463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1776810029979742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7235169464881008, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.2916579539735467, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9911283053704113, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9243465222921883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8873452783784546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2225465944858969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6550386521529494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9192597579858959, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12108524416333205, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.3804172597844158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15075613454129821, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0676009734939296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3086826285251878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2575048383623784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2845453190418108, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.49324779038224076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38738871792331897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.839349111765627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3740143440326652, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2968858741150007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.411942321771668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24761393550146668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07554767556553432, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2638008698590712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5121102702162201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6468145572988286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.340673181406096, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9911283053704113, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8933602302195082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2575048383623784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6028870148190343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.653892576598585, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.0533500342168525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.839349111765627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4958579948944097, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3669929842243003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8873452783784546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2575048383623784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4382183080125047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2638008698590712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.9181420042420845, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.839349111765627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3214588217470178, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05352504690665816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2575048383623784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7213425442875034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20751419407112223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.603702671285254, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7307342533833192, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3700497571575735, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03642534651275605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.8987483489107815, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3214588217470178, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.900336043788613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8645478209501416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6825553734090819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.008199698699710711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12230789419966343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5755355168164225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4145070911256323, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.89627239046998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2189282727514852, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.839349111765627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2571624281905778, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4864001084100699, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8873452783784546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.709437139206896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18112747333062323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7232690930510179, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8208999025078307, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2638008698590712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44862254219145137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.3804172597844158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9911283053704113, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8933602302195082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4123940852759702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8060012309447664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0387575373866853, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9014521470279824, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.09921003003224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.519605616362474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3214588217470178, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.998026466533866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2575048383623784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0330181228519821, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0784058211630883, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.839349111765627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3214588217470178, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48891760948553736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1802373621234483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2575048383623784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0846178606431827, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.839349111765627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3214588217470178, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2471131054382243, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2492765073141088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3519741647467813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.411942321771668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17678918279299446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20861014220351187, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05109777715694498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31252982101396243, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.3804172597844158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3302766263375199, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48295410546779377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4292658036143235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4876729474747192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8816312223795675, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.419360963266858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.3804172597844158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.38455926608330704, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8933602302195082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4953199572504698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27435626776036903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9160988499629551, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.839349111765627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3214588217470178, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6401038367382099, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2569566245918495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8873452783784546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.411942321771668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14698111627775046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5356205067982244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2638008698590712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48201744698658394, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.3804172597844158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6631395077731168, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09655424444779576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09864482788925555, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8933602302195082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.411942321771668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7704353679921077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0018153352273378998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26429035409978885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5881722284456795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4895887133761188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023772001859670766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3069451875129545, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.7775453020011907, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3214588217470178, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0783597841415005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8089817751357172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38089903424132376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7735213375860477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5143439600322963, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1392945971606924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.324194863961202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4513639973163928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182634716617232, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5865649214182398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9954891878597895, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.6696614410098074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7148147012468448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9577104624031718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.547493890134265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2976161755867155, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3108149393637913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1414026123927914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8186695227696992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1329950547687875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0320118805306342, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7735213375860477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5255633520436891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5216813558632065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08191246051507739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.9161436755470937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32624806663657463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9383507859386829, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.033623104485043395, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.145375117375181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6878544933447771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.416117811511878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4305552704008109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5484609137154935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.968823602605952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5732321170551722, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16156980837840507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1414026123927914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8186695227696992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7062721138122569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3729098978956741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2566499801743304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5255633520436891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.010910185161291913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.143932647351826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32624806663657463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4665815784285785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5695657308934843, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.990914690394429, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5643511268178261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.326609972246196, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11339852815825163, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48824852693171206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5102436630724875, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6283070853444208, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0783597841415005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0897289836216142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6781330779803432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1606067395806268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7735213375860477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5143439600322963, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1392945971606924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.324194863961202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.779577501196612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0959665396807341, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0765460857147615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182634716617232, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1888625914311237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8715999306615512, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.8321314409436855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31819205442783105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9577104624031718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.547493890134265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.49637211431412054, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29383319452632284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3655773837460479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2322810129498773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0546497157822043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4344378403632789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6895430860843796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9610746254620726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5932342114416398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9207962728892665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.8719169595123724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5565426778509255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2536386007652552, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3489856466751329, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6878544933447771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.532110404527977, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3260507138688347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3806686400036856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18752028588172037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2221092076184152, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0783597841415005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8089817751357172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38089903424132376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7735213375860477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5143439600322963, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4958261782101676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8808807304490349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.136512961147955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182634716617232, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5865649214182398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5611630558811869, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.7014372941667393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7148147012468448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9577104624031718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4612132277527485, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2976161755867155, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4273009996338183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.794108254851654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8186695227696992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6781330779803432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.546468951197767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7735213375860477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7826260178231215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3398890291492334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6820373404089963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.01609613429743, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6623829795527143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182634716617232, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.360097583254406, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2747732469959938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6576398656832844, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9623866703513662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.847130820266525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.49637211431412054, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16156980837840507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3655773837460479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8186695227696992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8933602302195082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2357820533099781, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25574272604901915, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3134078026047944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4440150088066983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6305375872189223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.630805665203205, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9959121470121599, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0015603455479665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49550300718849166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3162284044879087, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6946041280669442, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.416117811511878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11339852815825163, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.381674730480273, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5095125668123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.270226161367039, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7849589898614288, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1414026123927914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8676643437382515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2392374897405944, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8773086214447062, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5255633520436891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4440150088066983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.324194863961202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.369275550355717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32624806663657463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9015685547817504, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4865426209981842, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5865649214182398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5140069075340332, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.6696614410098074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7148147012468448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48824852693171206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5102436630724875, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0184000074621575, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37681204691187253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4089529961805036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0897289836216142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4334851749845973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1030257984169596, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7735213375860477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4972016784004365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3398890291492334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19373076230976366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7824934071651186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2586888144641469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0765460857147615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6073064747927658, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3666377775961274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2747732469959938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.822464769089731, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0822620669288312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3471077699666618, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.214106125022031, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6591021152411687, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16156980837840507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.815365617338098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45734496672472286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6781330779803432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0320118805306342, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15475451036796173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18061251543368406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4440150088066983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45387090771936656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.143932647351826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12220609788800199, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3432511889370404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0440993902683795, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.349896121417533, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3902556834778242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.249677758790297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1784214049503086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.968823602605952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1920135923292718, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04019025861156453, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3655773837460479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0510429462932551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0320118805306342, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4087686534408372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23147254435439552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5216813558632065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23268257353776922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.143932647351826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03967950991982433, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10909441070767402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3162284044879087, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2525628252773604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.6696614410098074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3263187446668128, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4357887214820611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5095125668123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2976161755867155, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37681204691187253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4089529961805036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8186695227696992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17614798715540197, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10645420596181543, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5883898079856595, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5803498963013087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9279864858527422, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19373076230976366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7824934071651186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2586888144641469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41942519077221196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4813401677006044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7751372255513627, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6427850410121838, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.660605752961707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8319196616719904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5963140253563732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.209886403805147, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6591021152411687, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16156980837840507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3655773837460479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18062779305509347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0546497157822043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0320118805306342, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6895430860843796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0138932463768267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17217664950601985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45387090771936656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.345856488310936, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.325838081863013, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2311913369161382, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3489856466751329, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6878544933447771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.416117811511878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.87141791519326, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3806686400036856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14330543800562667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1920135923292718, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.512587945542665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9264519956574881, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8089817751357172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38089903424132376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3229451219496313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5509152392076466, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1392945971606924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9204425985418092, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4513639973163928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.179934524338157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182634716617232, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5865649214182398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3010226735533038, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.6696614410098074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7148147012468448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9577104624031718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.547493890134265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2976161755867155, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7303377191761469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4089529961805036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0897289836216142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3660012944634716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4154834439702828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7735213375860477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19891091113641945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3398890291492334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.324194863961202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7824934071651186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2586888144641469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41942519077221196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20637124808854534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0363394041585632, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.760364477863349, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.041125760736984, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3471077699666618, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.214106125022031, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6591021152411687, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46633764240851006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3937445430957465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8186695227696992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2193069793362343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.546468951197767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7808326688465452, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5255633520436891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3398890291492334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.49743518644614315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.9161436755470937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0361386440617453, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182634716617232, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.571245828614607, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8888951600325666, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.037148458737031, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10269588059951792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9623866703513662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.847130820266525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04821147582203972, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1414026123927914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8186695227696992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7640058210743879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3729098978956741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6703498082651478, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1984538985434412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4440150088066983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45387090771936656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.9161436755470937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2314334810840195, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9015685547817504, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182634716617232, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.09510287671565032, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8888951600325666, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.027808233748142508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48824852693171206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.847130820266525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5018215278256624, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1414026123927914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.55651698861327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8089817751357172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0320118805306342, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05950032403568828, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23138931818866032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5216813558632065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9128881878193584, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4513639973163928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0444548011071388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182634716617232, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5865649214182398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6893870576656069, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.416117811511878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5808612010798737, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.099939103977734, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2976161755867155, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16156980837840507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1414026123927914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8728496158514627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5374285251663549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9322613044757944, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8891185130167675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5803498963013087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9279864858527422, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2242154561724788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.018625566290435, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.541727930598787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4665815784285785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.79091105406602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6516664303748676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0712129276396878, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.416117811511878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11339852815825163, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.45435537837456647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.209886403805147, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.270226161367039, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28177074812142094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1414026123927914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.07475644944541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8089817751357172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7179582331114212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2566499801743304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5143439600322963, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1392945971606924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.324194863961202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4513639973163928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32624806663657463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182634716617232, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3162284044879087, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9954891878597895, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.6696614410098074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3263187446668128, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48824852693171206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.547493890134265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5545647621946858, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6693284268911552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1414026123927914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8186695227696992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5572692279656413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0320118805306342, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7735213375860477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23138931818866032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.41998599799763725, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7021846701341794, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.594722951376755, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.541727930598787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5565426778509255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.658690992519821, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.011142825829025371, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6946041280669442, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -6.456407187523391, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35111446597703605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.45435537837456647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.275455506049428, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3485882631131034, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37681204691187253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4089529961805036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8186695227696992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4334851749845973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5588276197171858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7735213375860477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4972016784004365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3398890291492334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19373076230976366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.779577501196612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6623829795527143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41942519077221196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4813401677006044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48804474614923304, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.660605752961707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7015250853394241, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5963140253563732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0527596595044253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7299442973191546, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1414026123927914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8186695227696992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30346029184119916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38089903424132376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25574272604901915, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5255633520436891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1392945971606924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2974952706850036, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4513639973163928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.541727930598787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4665815784285785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38326870874025626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5865649214182398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6047866762657178, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.6696614410098074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11339852815825163, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.45435537837456647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.968823602605952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5846511323202896, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.363332298349745, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0386543239459685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8186695227696992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0546497157822043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.050641684005530485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6895430860843796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9610746254620726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9279864858527422, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31509407146259194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7824934071651186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5565426778509255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4813401677006044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3489856466751329, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6878544933447771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.660605752961707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8428214473535767, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13491513433142227, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.32759759534881383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26554860360900334, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6752601134540619, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1414026123927914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6804891096928456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1329950547687875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0320118805306342, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7735213375860477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.671271633838091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3398890291492334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6635101211031103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.9161436755470937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32624806663657463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182634716617232, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5931479098863264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8888951600325666, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.416117811511878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35111446597703605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9623866703513662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.847130820266525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1920135923292718, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16156980837840507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8601712550683094, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8186695227696992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6781330779803432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0320118805306342, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25574272604901915, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6281026276976944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5216813558632065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.010910185161291913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.237370977601834, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32624806663657463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.418208202040536, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38326870874025626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.544271597081914, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2270420988234512, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.198869392202769, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35111446597703605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.068663364397701, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3485882631131034, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6349940320823022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8186695227696992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0844000887722585, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6735680620256844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31256751481098616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7013545006752986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3398890291492334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08191246051507739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.265439814476747, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2314334810840195, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18884779878009716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.571245828614607, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5273653303192372, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.199047850597792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.027808233748142508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9623866703513662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.467929470005573, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.26636158603584725, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3991578380514652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.322321257983341, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.235168977478303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5487436011604074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0320118805306342, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7735213375860477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5255633520436891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5216813558632065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45387090771936656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.237370977601834, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32624806663657463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.20971997185756, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10909441070767402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1656116471460702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6878544933447771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.855112688119538, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.024679650827084676, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3985653379913707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.968823602605952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1920135923292718, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0783597841415005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0897289836216142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8933602302195082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2357820533099781, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4087686534408372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4972016784004365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5057267604551399, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7014727915344512, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.091085777923221, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32624806663657463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.533633844617218, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3162284044879087, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6927459340920531, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.6696614410098074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31819205442783105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3471077699666618, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.826796561011607, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2976161755867155, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0783597841415005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0897289836216142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06067353725983049, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.546468951197767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7808326688465452, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4972016784004365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3398890291492334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08191246051507739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.9161436755470937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6623829795527143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7323388744456096, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2747732469959938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.760364477863349, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.16934264599641935, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3471077699666618, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.847130820266525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.49637211431412054, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16519301637441203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3937445430957465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8186695227696992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1329950547687875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.546468951197767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7735213375860477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5255633520436891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5216813558632065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08191246051507739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.015218269293996, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2314334810840195, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5565426778509255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8182634716617232, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.571245828614607, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6878544933447771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.7344465200829253, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35111446597703605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5214351307505865, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.847130820266525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.26636158603584725, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.49906136440058135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4089529961805036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8186695227696992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20730258013319225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.002247937521104859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7735213375860477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8269386001043304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7794166190429032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2450645142032385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.100021496568418, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32624806663657463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41942519077221196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8648356091637162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3666377775961274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07736667372445416, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4298942349237731, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35111446597703605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.35776112106203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.430082523588375, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6591021152411687, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1069357700286705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3670221001015186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8186695227696992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6781330779803432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07969065756827742, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7735213375860477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2796418962125905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7794166190429032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46196086586681273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.234099775719695, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14347923826552667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42774750800343925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8648356091637162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3821195459506115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6882285197383888, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4298942349237731, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35111446597703605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.35776112106203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.430082523588375, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6591021152411687, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.49906136440058135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.971424934775425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4902955003912701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1526028094574507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.694951517759981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7735213375860477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0988901010020846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7805043109775592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2450645142032385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.948958294926838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32624806663657463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41942519077221196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8648356091637162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3666377775961274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.380426533029087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4298942349237731, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35111446597703605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8334901112711004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.738973900465893, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6591021152411687, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.49906136440058135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3571583878867552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10260079515180848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23778606002839953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5486245028677911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46627459358883167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8667193372881444, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7805043109775592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2450645142032385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.948958294926838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32624806663657463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41942519077221196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2403921092300965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3666377775961274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07736667372445416, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8225784194845842, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09844537604862069, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.681438245599314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.738973900465893, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6591021152411687, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0060760087792824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4089529961805036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8186695227696992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09796700205706799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3372409499256175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7735213375860477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8269386001043304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21519835028411105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2231005162519879, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.100021496568418, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5688065276812599, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41942519077221196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.774967937442172, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.716119404148818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7061155131366637, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4298942349237731, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.036481154487378875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.35776112106203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.968823602605952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1920135923292718, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4189528583365063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4089529961805036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5249840104463361, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.030702503724809427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19723226120185744, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4131536666367968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.062411702833977456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03203489355621003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19373076230976366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.100021496568418, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32624806663657463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41942519077221196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.023509609832961353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0349394446398559, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2660511748853289, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9906594504878797, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12981553078714814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5963140253563732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.968823602605952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6591021152411687, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37681204691187253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5730165822892017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7843976558261122, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5160421927296676, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.694951517759981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46627459358883167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.78378814447087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2996876839370013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8713969211004103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7824934071651186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32624806663657463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41942519077221196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2582410864999283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3666377775961274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07736667372445416, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.13678578175534495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12981553078714814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5963140253563732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.968823602605952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6591021152411687, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3061882746428646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4089529961805036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5298982238091754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6285135639277253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.002247937521104859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5878876709986259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8269386001043304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7794166190429032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2450645142032385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.100021496568418, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8950920228444847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41942519077221196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8648356091637162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5848018844341407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07736667372445416, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4298942349237731, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35111446597703605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3498406199613442, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.430082523588375, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6591021152411687, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.49906136440058135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.176228574594073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3110174645241729, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6103155654068837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.002247937521104859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0391761561752255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0233524724325027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3722931647213392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2450645142032385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.100021496568418, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32624806663657463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5548333549843715, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.774967937442172, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3894591264099687, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0462758684843366, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.131290805094291, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35111446597703605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.35776112106203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.430082523588375, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2693045066531898, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37681204691187253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4089529961805036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8186695227696992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010991718330299896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.694951517759981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1802956414995591, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5217040197482741, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03203489355621003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19373076230976366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7824934071651186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32624806663657463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41942519077221196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7480617549174905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3666377775961274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8111966423180783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.993370180213144, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12981553078714814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1711919548674411, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.968823602605952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9364541666321512, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.49906136440058135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.764471632147408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8186695227696992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6885744680255026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11982912018764433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7735213375860477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8667193372881444, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7805043109775592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2450645142032385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.100021496568418, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32624806663657463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.618121728012555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8648356091637162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3666377775961274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07736667372445416, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4298942349237731, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35111446597703605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.35776112106203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.120354066555226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6591021152411687, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0399450874397347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3655773837460479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03303917305273624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6603847667728169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6696770795623526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.799215196594341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0314068280337094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1392945971606924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.735587794491504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.865746915922275, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2807554146693012, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2311913369161382, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.716119404148818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15069589067633915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5890780872105998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7155111728778338, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6261948457052817, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3823676063227355, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.39967765030505586, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0298589958689763, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3655773837460479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3432812282059774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6603847667728169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8849193697740926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.320922379564008, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0314068280337094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1392945971606924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.735587794491504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.231347581446897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4529299184167436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2311913369161382, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.716119404148818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15069589067633915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9172009358610835, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7155111728778338, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6261948457052817, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2891099519359503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1837482122431306, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0399450874397347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3655773837460479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6778576778227954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6603847667728169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8849193697740926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.320922379564008, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0314068280337094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1392945971606924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.735587794491504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.865746915922275, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2311913369161382, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.716119404148818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15069589067633915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5890780872105998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7155111728778338, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6261948457052817, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2891099519359503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1837482122431306, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0399450874397347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3655773837460479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3432812282059774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6603847667728169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026529979359228628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.320922379564008, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0314068280337094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1392945971606924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4728953568758814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.865746915922275, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5274952520021094, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.716119404148818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10034759028688439, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6077443674186208, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0826787418748215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6261948457052817, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2891099519359503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1837482122431306, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0399450874397347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1738173498289197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4775910401055442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6603847667728169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8849193697740926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.320922379564008, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0314068280337094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0955795060973163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.735587794491504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.60951891197891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4468281128639877, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4683534607349702, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.716119404148818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5765645817610009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5890780872105998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3148174720969208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4066256981222238, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2891099519359503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1837482122431306, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0399450874397347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3655773837460479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3432812282059774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8469280410500357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8849193697740926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9805142917054055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0314068280337094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1392945971606924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.735587794491504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.865746915922275, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4374504073419499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2311913369161382, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.716119404148818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5448066223804683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5890780872105998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7155111728778338, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6261948457052817, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2891099519359503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1837482122431306, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06414881646336346, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3655773837460479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3432812282059774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6603847667728169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1698316370935261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.320922379564008, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0314068280337094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1392945971606924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5360243581154239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.865746915922275, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22469356807747887, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2311913369161382, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.716119404148818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.012631483242768887, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5890780872105998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7155111728778338, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6261948457052817, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2891099519359503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1837482122431306, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0399450874397347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6032459193472681, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3432812282059774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6603847667728169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8521529016118898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.320922379564008, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4062079005641477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1392945971606924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3212541502659736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.059177366234524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2311913369161382, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.716119404148818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.34811565014264184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5890780872105998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7155111728778338, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6261948457052817, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2891099519359503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1837482122431306, enabled: true}
species:
  - id: 77
    best_fitness: 10
    last_improved: 69
    created: 54
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10062, 10063, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080]
    representative:
      id: 9925
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.22314217799644775, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6657079676875312, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0865367687096277, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8933602302195082, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.3493485306584108, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3474420177229055, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.3906847789667055, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.3398890291492334, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.34162312943945616, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.6765239338569367, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6623829795527143, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.5565426778509255, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5069084211485362, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.31219406443221054, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.035342273002238, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -4.767762871881899, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.31819205442783105, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.1304515835285367, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.6638042486974647, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.3214588217470178, enabled: true}
  - id: 107
    best_fitness: 8.124622408799784
    last_improved: 95
    created: 94
    members: [10061, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091]
    representative:
      id: 9989
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.49906136440058135, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.4089529961805036, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8186695227696992, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6781330779803432, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.694951517759981, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.761621888546836, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9315229383696295, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7794166190429032, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.2450645142032385, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.792506944001783, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.0906672359795606, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2660656022576595, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.2460037299430775, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.2589697929279233, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.07736667372445416, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4298942349237731, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.5199945611706045, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.35776112106203, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -4.430082523588375, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.17741198670463354, enabled: true}
  - id: 110
    best_fitness: 1.968313473120429
    last_improved: 98
    created: 95
    members: [10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9970
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0399450874397347, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3655773837460479, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.3432812282059774, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.6603847667728169, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8849193697740926, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.320922379564008, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0314068280337094, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.1392945971606924, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.735587794491504, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.865746915922275, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.34489543718772886, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.29417551103441, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.2311913369161382, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.716119404148818, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.15069589067633915, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5890780872105998, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7155111728778338, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6261948457052817, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.2891099519359503, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.1837482122431306, enabled: true}
  - id: 117
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10064]
    representative:
      id: 10064
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7303377191761469, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.4089529961805036, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0897289836216142, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.3660012944634716, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4154834439702828, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7735213375860477, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.19891091113641945, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.3398890291492334, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.324194863961202, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.7824934071651186, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.2586888144641469, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.41942519077221196, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.20637124808854534, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.420944666522463, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.0363394041585632, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -4.760364477863349, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.041125760736984, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3471077699666618, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -3.214106125022031, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.6591021152411687, enabled: true}
champion:
  fitness: 10
  generation: 11
  genome:
    id: 1103
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15643128152724017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2637653503797237, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4094758150084958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43635047363809565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.145427276987048, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6950522115574008, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8123146165296624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0869581026997583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5573068159637582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9028049120765176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6384668100551351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.28355718815407216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4296409378139734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8725720889886586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0187060820780585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2359087574697019, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3264308875058841, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4239527236885943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7272769011289233, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9138985150369308, enabled: true}
history:
  - [0, 0.5681055740212146, 0.0058666630391312835, 0.056516435331538696, 0, 10, 4, 5.7, 20, 0]
  - [1, 0.9199234352114717, 0.07883042366432724, 0.20924124247321235, 0, 196, 3, 5.4, 20, 0]
  - [2, 4.115883845015952, 0.23493171772766158, 0.569379568590302, 0, 233, 1, 5.1000000000000005, 20, 0]
  - [3, 4.115883845015952, 0.137032852075222, 0.47605777871418575, 0, 300, 4, 4.800000000000001, 20, 0]
  - [4, 4.115883845015952, 0.236561649573403, 0.6118869972328944, 0, 400, 6, 5.1000000000000005, 20, 0]
  - [5, 9.18916143450263, 0.3698962572943338, 1.1307569510954272, 0, 543, 3, 4.800000000000001, 20, 0]
  - [6, 9.18916143450263, 0.7311660512109163, 1.386446128331322, 0, 618, 7, 5.1000000000000005, 20, 0]
  - [7, 9.18916143450263, 1.0098807215989871, 1.6842050814115639, 0, 715, 4, 4.800000000000001, 20, 0]
  - [8, 9.18916143450263, 1.070690607927205, 1.7636694748794202, 0, 800, 4, 4.500000000000001, 20, 0]
  - [9, 9.18916143450263, 1.2154326945598009, 1.8670839376890462, 0, 900, 12, 4.800000000000001, 20, 0]
  - [10, 8.375803246125079, 1.3409946419623808, 2.093660414817675, 0, 1015, 14, 5.1000000000000005, 20, 0]
  - [11, 10, 1.6747309757315523, 2.2903278836301277, 0, 1103, 7, 5.4, 20, 0]
  - [12, 10, 1.63051330036026, 2.09344795027217, 0, 1200, 9, 5.7, 20, 0]
  - [13, 10, 1.829057887459071, 2.4141186616100248, 0, 1300, 5, 5.7, 20, 0]
  - [14, 10, 1.436761527682335, 2.183094976648758, 0, 1424, 8, 6, 20, 0]
  - [15, 10, 1.7006225487359266, 2.0924413841992546, 0, 1500, 9, 6.3, 20, 0]
  - [16, 10, 1.3114818450115797, 2.2194578204957565, 0, 1600, 7, 6.6, 20, 0]
  - [17, 10, 1.5550173509510086, 2.127309614619948, 0, 1700, 7, 6.8999999999999995, 20, 0]
  - [18, 10, 2.0926491244605185, 2.6193699372319963, 0, 1800, 8, 7.199999999999999, 20, 0]
  - [19, 10, 1.8166490535644602, 2.629594950242565, 0, 1900, 6, 7.499999999999999, 20, 0]
  - [20, 10, 1.6516757649292415, 2.485786685913901, 0, 2014, 6, 7.799999999999999, 20, 0]
  - [21, 10, 1.7303977908786556, 2.416653922362088, 0, 2112, 6, 8.1, 20, 0]
  - [22, 10, 1.6395486458000454, 2.395520758712488, 0, 2219, 5, 8.1, 20, 0]
  - [23, 10, 1.8641344505645807, 2.5117441386183796, 0, 2335, 6, 8.4, 20, 0]
  - [24, 10, 1.6954430940126934, 2.320488234742135, 0, 2415, 7, 8.700000000000001, 20, 0]
  - [25, 10, 1.7027330832104, 2.3062049239431373, 0, 2513, 3, 8.4, 20, 0]
  - [26, 10, 1.9853596682791261, 2.5730780891908314, 0, 2625, 6, 8.700000000000001, 20, 0]
  - [27, 9.420494333489835, 1.660480553025506, 2.433816361222227, 0, 2755, 5, 8.700000000000001, 20, 0]
  - [28, 9.420494333489835, 2.0093336125404617, 2.438286639423637, 0, 2859, 6, 9.000000000000002, 20, 0]
  - [29, 9.420494333489835, 1.4620807282967467, 2.0991257418704685, 0, 2912, 4, 8.700000000000001, 20, 0]
  - [30, 9.420494333489835, 1.7929075110238788, 2.2805165711154896, 0, 3000, 3, 8.4, 20, 0]
  - [31, 9.420494333489835, 1.6855129001948197, 2.4754688249630714, 0, 3100, 3, 8.1, 20, 0]
  - [32, 9.420494333489835, 1.5007954090715896, 2.0738945403577898, 0, 3200, 4, 7.8, 20, 0]
  - [33, 9.420494333489835, 1.0442690370492864, 1.9376951217461202, 0, 3300, 4, 7.5, 20, 0]
  - [34, 9.420494333489835, 1.9636337408949314, 2.5791851990779913, 0, 3400, 8, 7.8, 20, 0]
  - [35, 9.51279271167076, 2.155089649001501, 2.4501448672392425, 0, 3568, 4, 7.5, 20, 0]
  - [36, 9.51279271167076, 1.7821535390291825, 2.3307104144737374, 0, 3600, 4, 7.2, 20, 0]
  - [37, 10, 1.729447023920597, 2.510768289949266, 0, 3712, 5, 7.2, 20, 0]
  - [38, 10, 2.222799434283408, 2.4478597444733405, 0, 3800, 6, 7.5, 20, 0]
  - [39, 10, 1.5269163319990204, 2.0337108002738735, 0, 3900, 4, 7.2, 20, 0]
  - [40, 10, 1.6722845485054412, 2.1940981489738816, 0, 4000, 6, 7.5, 20, 0]
  - [41, 10, 1.6085733314938424, 2.2931692500457466, 0, 4100, 7, 7.8, 20, 0]
  - [42, 10, 2.2970419076743833, 2.8008746723555196, 0, 4200, 7, 8.1, 20, 0]
  - [43, 10, 2.2575741589390015, 2.6869636493472573, 0, 4300, 6, 8.4, 20, 0]
  - [44, 10, 2.2711735797759784, 2.5743957268564874, 0, 4400, 7, 8.700000000000001, 20, 0]
  - [45, 10, 2.2404147740089395, 2.804868772731848, 0, 4536, 6, 9.000000000000002, 20, 0]
  - [46, 10, 2.2343551634487047, 2.6748443455142876, 0, 4600, 5, 9.000000000000002, 20, 0]
  - [47, 10, 2.6204801624936698, 2.805473263141171, 0, 4736, 5, 9.000000000000002, 20, 0]
  - [48, 10, 1.4727493395823623, 2.3400517882133482, 0, 4820, 5, 9.000000000000002, 20, 0]
  - [49, 10, 2.235527426200894, 2.565534300496975, 0, 4935, 6, 9.300000000000002, 20, 0]
  - [50, 10, 1.86218112139185, 2.4564301633750447, 0, 5023, 5, 9.300000000000002, 20, 0]
  - [51, 10, 2.1395450064082366, 2.9118621068152195, 0, 5146, 5, 9.300000000000002, 20, 0]
  - [52, 10, 1.9337717033829411, 2.8073494235579655, 0, 5200, 5, 9.300000000000002, 20, 0]
  - [53, 10, 2.2055714534809514, 2.883315777371719, 0, 5300, 3, 9.000000000000002, 20, 0]
  - [54, 10, 1.876576751655311, 2.616522108266805, 0, 5400, 5, 9.000000000000002, 20, 0]
  - [55, 10, 2.0708497032665605, 2.7180306453246685, 0, 5500, 5, 9.000000000000002, 20, 0]
  - [56, 10, 1.826774952308702, 2.758544179941438, 0, 5600, 6, 9.300000000000002, 20, 0]
  - [57, 10, 1.8854584004263446, 2.8745146747785277, 0, 5700, 5, 9.300000000000002, 20, 0]
  - [58, 10, 1.6523490210711218, 2.5094756808486176, 0, 5800, 5, 9.300000000000002, 20, 0]
  - [59, 10, 1.3276320489834637, 2.333060789426596, 0, 5900, 5, 9.300000000000002, 20, 0]
  - [60, 10, 2.2774073712834677, 3.055620236527583, 0, 6000, 6, 9.600000000000003, 20, 0]
  - [61, 10, 1.857925620023123, 2.8168481474572826, 0, 6100, 4, 9.300000000000002, 20, 0]
  - [62, 10, 1.9125292426374028, 2.8264931226226104, 0, 6200, 5, 9.300000000000002, 20, 0]
  - [63, 10, 1.5941496302992477, 2.4111283188546384, 0, 6300, 5, 9.300000000000002, 20, 0]
  - [64, 10, 1.7141542222864041, 2.4565219701791614, 0, 6400, 5, 9.300000000000002, 20, 0]
  - [65, 10, 1.5681349756257301, 2.0737008753973987, 0, 6500, 6, 9.600000000000003, 20, 0]
  - [66, 10, 1.954404686188145, 2.6600002673483965, 0, 6600, 7, 9.900000000000004, 20, 0]
  - [67, 10, 1.5953311777896415, 2.3825707829751757, 0, 6700, 5, 9.900000000000004, 20, 0]
  - [68, 10, 1.7204562762376825, 2.633022296595741, 0, 6800, 5, 9.900000000000004, 20, 0]
  - [69, 10, 1.9037574962291002, 2.744819203515517, 0, 6900, 5, 9.900000000000004, 20, 0]
  - [70, 10, 1.568138710299094, 2.531153696876107, 0, 7000, 6, 10.200000000000005, 20, 0]
  - [71, 10, 1.6162995055617042, 2.3810478344931885, 0, 7100, 5, 10.200000000000005, 20, 0]
  - [72, 10, 1.9002178884559788, 2.7363285068447576, 0, 7200, 6, 10.500000000000005, 20.01, 0.01]
  - [73, 10, 1.756221285524872, 2.42623513524913, 0, 7300, 6, 10.800000000000006, 20, 0]
  - [74, 10, 1.6983326370272678, 2.589887429768433, 0, 7400, 3, 10.500000000000005, 20.01, 0.01]
  - [75, 10, 1.5386098752664032, 2.7590375171144577, 0, 7500, 3, 10.200000000000005, 20, 0]
  - [76, 10, 1.8455564006549263, 2.667196053019637, 0, 7600, 3, 9.900000000000004, 20, 0]
  - [77, 10, 1.5468571284949866, 2.577018922126562, 0, 7700, 3, 9.600000000000003, 20, 0]
  - [78, 10, 1.5693601907692496, 2.600026365711691, 0, 7800, 4, 9.300000000000002, 20, 0]
  - [79, 10, 1.380286531498149, 2.637186163817648, 0, 7900, 3, 9.000000000000002, 20, 0]
  - [80, 10, 1.3755238083260235, 2.653014269792954, 0, 8000, 3, 8.700000000000001, 20, 0]
  - [81, 10, 1.6420696956850171, 2.652416696496271, 0, 8100, 3, 8.4, 20, 0]
  - [82, 10, 1.3001529655029787, 2.3278181498454353, 0, 8200, 5, 8.4, 20, 0]
  - [83, 10, 1.6126958411223598, 2.346234826785799, 0, 8300, 4, 8.1, 20.01, 0.01]
  - [84, 10, 1.607328090974569, 2.592087031272056, 0, 8400, 5, 8.1, 20, 0]
  - [85, 10, 1.7684498971633864, 2.7271424644520357, 0, 8500, 5, 8.1, 20, 0]
  - [86, 10, 1.4382131833454879, 2.4565462782226883, 0, 8600, 4, 7.8, 20, 0]
  - [87, 10, 1.575037715099013, 2.491267662457236, 0, 8700, 6, 8.1, 20, 0]
  - [88, 10, 1.5430513334020146, 2.6603696647318062, 0, 8800, 5, 8.1, 20, 0]
  - [89, 10, 1.504259067137849, 2.6326078977305567, 0, 8900, 5, 8.1, 20.01, 0.01]
  - [90, 10, 1.5229269500370697, 2.4547606934414614, 0, 9000, 3, 7.8, 20, 0]
  - [91, 10, 1.7086134059459632, 2.3612695515490003, 0, 9100, 2, 7.5, 20, 0]
  - [92, 10, 1.2472868365368264, 2.093419986535294, 0, 9200, 1, 7.2, 20.01, 0.01]
  - [93, 10, 1.3061842496591072, 1.8663742753897936, 0, 9300, 2, 6.9, 20, 0]
  - [94, 10, 0.882234099160437, 1.59620348107874, 0, 9400, 3, 6.6000000000000005, 20, 0]
  - [95, 10, 0.8982332454611565, 1.7753052188831253, 0, 9500, 8, 6.9, 20.01, 0.01]
  - [96, 10, 1.0962918980150087, 2.026451909424387, 0, 9600, 6, 7.2, 20, 0]
  - [97, 10, 1.204425205168046, 2.3107921088158143, 0, 9700, 5, 7.2, 20, 0]
  - [98, 10, 1.3260387570604764, 1.971255535200992, 0, 9800, 7, 7.5, 20, 0]
  - [99, 10, 1.3743584181885282, 2.2144702726164063, 0, 9900, 6, 7.8, 20, 0]
# checksum 752b05033491c110
