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

rng: 10053468305192581415 981270640861218771 5412774310325752186 16098992499672769201 4636533467526904296 10393042184992799508 13035129359028235204 13705328523240559751 6642006948808820684 1393260905250769538 4310671074419274101 2429413242936609079 1131937567123144817 5296871948177587888 2002802133272138467 15229657827221852951 2405393424298741801 4628625766150829037 15231728154554182913 6117913907532891883 17565306501044108543 1907958212161255421 13173311809068147845 236786740597093181 3272751584501502521 14862541088957221078 10722217581595399113 11569162096943981103 3567944870074846923 3018014998334191839 10147570581509327760 13394383260057004082 10476951041389392231 2134308760690389125 16238504155622227625 12296045166290866283 14847657344808329777 2869964968126164591 7335890240675398154 14552916570199303019 7921121417411322438 8069387977167452695 17964832477917963939 11279736524527222708 8643658481008551838 4337471662924366269 18391272014796292336 903949721864476596 15215881343503314139 17355547978112299481 16624454238873912077 1058706787798907041 877658028010744847 13962036395653479582 3111881561476520167 131381048782226235 4031621746828814864 12817224246292939849 230820606330422846 10762131007289447070 17826049902468329966 8232761305815392016 4619337208764770490 9541826722095102887 1019784312952305232 10867486200803270245 778569809886506614 11538837438949567035 719099347066606941 5427167470390476945 9942679988485976909 12301092054215859543 12166908876356279373 6786716452365987641 62528553020717123 14356440312064999455 17979403636663749852 2722278533670445676 9070453651247328199 16188873635063959008 4745674576277856080 6175952462404072902 8359700311814825779 13550990064099893341 10267467491535422466 8079163477277300371 7459323141471097207 11698336896542428029 17983446798383490723 4350255557514686641 9131413990015203120 16763603991699657116 8184180177114545946 14288298155629960878 15379962451487866255 5865200143124996424 1558519258097760624 3004159411345397547 10264216505467221752 12807598015201342718 2534320169046903510 6385938186131944742 6395931879270037876 857624880365809236 15930575809845498373 729212910674790858 301586893620380594 5987783233182493163 552892730357402873 5582237930539906001 14311569147749079030 11694234874508541434 11324638329312969741 11471554771606924155 4474340506635746672 3157291152326402819 2068822346866474675 9453750315441788841 17601741090317278201 15365474263927468327 4837799180381769187 10056843932492545837 15466903031948020492 10517374325559447810 3204034003566128464 17396358384558399492 6073475829751469980 17615344414817098230 15464240647671608668 434910030800907738 9514997217771714648 17167719691048726808 14031597343924683626 7803614705302040576 5487460349534889473 12448114494792196336 16794193985455097274 13823559147698828958 9017024767691862657 4629062566880816920 15844481463519741919 8356662931834274179 9664934526249830792 14562742561406189864 8657990399623156779 11372387703580793707 9205178511764253775 6569987624784827994 3460909715633205005 16568336112080910027 14044717065614760890 6059882987536831605 17002047827140754846 11308296486574729229 8625894677954948728 16434006679821453605 6872889390794362069 12299238128674587947 4097731304355868604 6571155851501700371 3903846943423347548 8482254739761309745 5993544307058806850 7202645735083004867 13461232273806216175 5490084588813238380 8362537191678937659 18352295280811522145 16612042170871454984 6110638963595712270 561140882521979750 6806341405093064526 842763272700303709 11348167954026040155 8144475955492340484 428297879169048754 9752926304021193208 13692210160530487062 13680960877524927497 17554441996480077372 10170273423602217939 7270834256476948978 14633313349922985921 12751753758372072644 6185231824714303039 11186570289252009452 7555711000609777340 6138584736152664674 12180402277745921186 1703998017992028729 371314379673804804 4320351442319744052 12832103972439660391 13188370012121824708 10624531347098199475 4859321767803931875 7333943212403078989 13943260063950549831 7972581737018045378 15212754865460818228 9318102901984172546 15931385157844398 16496239690863319071 17433689517258243819 2303836655807513976 17890911534059560863 12448771796708103648 12932844185832673683 1115313389271609077 9754499158262611067 12761104227321067439 9437709091828225144 1539774017944316202 14658555455624879101 3358669723087688415 15456600209956257066 18304513535069037816 7503034939055565802 2126540803733082298 9007622419642679243 15310753065301031981 9547183520104323222 1748474270411090791 10669640510371739744 5881196385206819183 161888194101584006 1722459688870856015 12218289881927482574 7014122928569135509 6172248880974103838 15346776143091016267 5534898675132128062 2586954717379501084 18351867456777321644 10183447066201159312 7848739219298571046 5226551675331856239 13458691839057524950 12195423148426133447 437695326682815851 17433319669870201868 13623452636146466926 12573866706329351273 5551745896923180091 3131269409283233300 15929904626806314435 7134962235968476006 11653281215922949739 11701236614852956836 7404725477682494223 5017067679182910872 9946110719558557906 11068624855967725397 172844944853603689 17477839305775557592 3996943425530533393 15029074091817877881 14473641599691769713 9260322497140274702 1722774647753926166 7468128055051430666 12730772841154612050 5823995034236111022 3315490956771949629 11085380271664249183 12221578252651261781 9205185902398868798 10292613765399609910 8211128954541465396 7808128854020409810 13904358436679210907 17013519249672967698 12856997636574027496 15563284145481592487 17288301743404063772 18393494502616902978 17218394637316850401 10287010454378266431 16022182578874683099 4317971579908955274 8069194057571787782 12161250949756180254 4817431315728280994 8782098669651951874 14319782348024542636 8461019842007698588 16151733944013002157 5446713251333248865 4814805532506447622 727425245300650743 15920151927699892860 138367507940482029 6663713298453416763 16380419571403091692 5893613996235437091 16016659709606336382 5182158947268064499 45497673128603771 14274711430018583527 15766813570401601635 17019396196477882160 8951898860737549125 12411020884363292668 16321587162119413520 2352525883626873681 16840645927927961980 9964905162157109896 5504987002548893143 12404127160802672722 9982279757483063027 8656770256577396016 5474886145824451679 86
next_genome_id: 10100
next_species_id: 147
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 9, 20], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 13, 28], [9, 7, 21], [10, 7, 23], [11, 8, 25], [12, 7, 27], [13, 5, 29]]
  splits: [[0, 7, 9], [2, 7, 10], [3, 7, 12], [3, 8, 11], [4, 5, 13]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.27461151065068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8113431990561569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4245579992745445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.850207206656535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.031812452677438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.224782750885495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36832659014696645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09401061914119552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5675371963036542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.880497423211365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.260824798088791, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7249283080338633, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.638222102154266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7622583235128664, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2340580711399281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.799783059376435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.016883379386881225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.6095591739146515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4469797379253713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26581090856955725, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.27461151065068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8113431990561569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31168721999469384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.850207206656535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.031812452677438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.224782750885495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36832659014696645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7823427416744635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5218128031319865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2245159309102338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.262776652620955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7249283080338633, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10072684330244575, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7622583235128664, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2340580711399281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8056575779683921, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.016883379386881225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.6095591739146515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1844240123831271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8604429258972366, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6275952721030738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09995203105163153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8638010261985565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.161168259280798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.031812452677438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.642105921315488, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36832659014696645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5555667316245012, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5218128031319865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.116605723106189, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.262776652620955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7249283080338633, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.638222102154266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0559953116857226, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2340580711399281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5317197591405485, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8981778976560124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.208649491227107, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4078742021211696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26581090856955725, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.121196631215613, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.200677060824027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6160116000074441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8985934741771859, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1722967149342844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.224782750885495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36832659014696645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09401061914119552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5218128031319865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2245159309102338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.262776652620955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9027760833073823, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.638222102154266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4554010389857031, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17471052505503082, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6934507883680865, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.016883379386881225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.734174067110721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4078742021211696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26581090856955725, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.27461151065068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36992548665345626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8135405749572444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49733670380886297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4024127214861433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8777071122128746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6568345959983499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09401061914119552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35884778548591123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.199851859357217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4715221233342843, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8134391560111314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.343298763792577, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7112044986128966, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.05022596734909, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5317197591405485, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14217599968799674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.6095591739146515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4469797379253713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26581090856955725, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.187508014435296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36992548665345626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5208882734557041, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8985934741771859, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4024127214861433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.224782750885495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2651687307285657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40603971175986486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5500919358873179, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.199851859357217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.577791762899095, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9027760833073823, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5668380111811963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5476300429658503, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2210698126004302, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6934507883680865, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8879802040319604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.734174067110721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4469797379253713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26581090856955725, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.547777559479772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09995203105163153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.372430762085584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15752995919820356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1722967149342844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.835391512997502, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36832659014696645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09401061914119552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4392389308841381, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.199851859357217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9192803980799815, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6042979522255949, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7928210631179143, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5476300429658503, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.05022596734909, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8753461269049567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14217599968799674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.6095591739146515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4469797379253713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26581090856955725, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.27461151065068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36992548665345626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2973026350920758, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7649899007361001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.031812452677438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.642105921315488, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36832659014696645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09401061914119552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.205434236873342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.199851859357217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4917483398331894, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8134391560111314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.343298763792577, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0559953116857226, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2340580711399281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5317197591405485, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7574740390037527, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.6095591739146515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4469797379253713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26581090856955725, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2426006196456276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09352481841162269, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4419881846858809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7313606852818983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.031812452677438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.642105921315488, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36832659014696645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06588181066932572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5675371963036542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.116605723106189, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3400433022144416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7249283080338633, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3095377209389336, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0559953116857226, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.46104267400441334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2023906199261254, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.21297177199864764, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.6095591739146515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4469797379253713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.421570269851156, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.27461151065068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09995203105163153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5208882734557041, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8985934741771859, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5558768680995465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7459682420688891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9543497780592636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19289695567833182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5218128031319865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2245159309102338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.262776652620955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9027760833073823, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.37689602004748485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7622583235128664, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33321529946247463, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6934507883680865, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.016883379386881225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.086440383278411, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4078742021211696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1417074138573584, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.27461151065068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3399874356794852, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.107847524067577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15752995919820356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.040742217479025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.224782750885495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36832659014696645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09401061914119552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.205434236873342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.199851859357217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4917483398331894, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5681611501021906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.343298763792577, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18789246372595692, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.05022596734909, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5317197591405485, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6223371039424179, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.6095591739146515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5393971362682852, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26581090856955725, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.253486626496408, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09995203105163153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5208882734557041, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8985934741771859, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.490871947961422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9074860372354814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36832659014696645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19289695567833182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5218128031319865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2245159309102338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6508229473909466, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9027760833073823, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7928210631179143, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7622583235128664, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2340580711399281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6934507883680865, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5653882864687894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.734174067110721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4078742021211696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26581090856955725, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.27461151065068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1920932270647936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.148291825550286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8767310070729611, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6344445554093125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.224782750885495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36832659014696645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06588181066932572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.40514746673980073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.116605723106189, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4917483398331894, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7249283080338633, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.343298763792577, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6776673088002185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39736146974619635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5317197591405485, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08865042442034199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.6095591739146515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7688552173945062, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2517396541642081, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.7235532403505025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5383320487022634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1795904252792344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.850207206656535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.031812452677438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.224782750885495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36832659014696645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09401061914119552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5675371963036542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.880497423211365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.260824798088791, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7249283080338633, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.638222102154266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1788134348294763, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6249333083118714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8927503466469903, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.016883379386881225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.6095591739146515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.4473016973703174, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26581090856955725, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.27461151065068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1920932270647936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.699895494677579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8767310070729611, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4659962527331185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.642105921315488, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36832659014696645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06588181066932572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5675371963036542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.116605723106189, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3400433022144416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7249283080338633, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.638222102154266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.21397920579363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22116792139597719, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5317197591405485, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3758996037829361, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.6095591739146515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4469797379253713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26581090856955725, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.27461151065068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8113431990561569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5208882734557041, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.850207206656535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.031812452677438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3038770189349798, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36832659014696645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19289695567833182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5675371963036542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.880497423211365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.260824798088791, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6585541386143693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.638222102154266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7622583235128664, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2340580711399281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.799783059376435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.016883379386881225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.6095591739146515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7822700173740467, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26581090856955725, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.27461151065068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.422153778186464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4245579992745445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6862225051064275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.446254721013935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9553204195758411, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36832659014696645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09401061914119552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5675371963036542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.880497423211365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.260824798088791, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7249283080338633, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.638222102154266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7622583235128664, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10759425993613897, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.799783059376435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48775826552319157, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.6095591739146515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4469797379253713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26581090856955725, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.27461151065068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36992548665345626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.140859032763401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15752995919820356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4024127214861433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.224782750885495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2651687307285657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5025475431933982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.205434236873342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.116605723106189, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3400433022144416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7249283080338633, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.638222102154266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.638575744848874, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2340580711399281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4539055682355062, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08865042442034199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.6095591739146515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.623342597170292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17843138164423, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.27461151065068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.499445993635092, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5208882734557041, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8985934741771859, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1722967149342844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0145844681827765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36832659014696645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19289695567833182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5218128031319865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4527280196364989, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.262776652620955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9027760833073823, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6209864003395275, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7622583235128664, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2340580711399281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.798315365033769, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.016883379386881225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.734174067110721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4078742021211696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26581090856955725, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.27461151065068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1920932270647936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4245579992745445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8767310070729611, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.031812452677438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.642105921315488, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36832659014696645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3065404926974973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18783324093989007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.116605723106189, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3400433022144416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7249283080338633, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.638222102154266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4079265873389284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2340580711399281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5317197591405485, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08865042442034199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.6095591739146515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4469797379253713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26581090856955725, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.27461151065068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8113431990561569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4245579992745445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0127830648555685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.031812452677438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7298772737965731, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36832659014696645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02727626868520662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5675371963036542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.416838273587433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46352976169010174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7249283080338633, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.638222102154266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7622583235128664, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5133343549653802, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.980157628300609, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30800517255905535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.6095591739146515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.2200123769374938, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26581090856955725, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.27461151065068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9408909961891195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4245579992745445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6409422416200644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0135424022364194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.642105921315488, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8053052547686652, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3351700715349045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8874005580435655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.231115074982416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.260824798088791, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7249283080338633, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3209043775835938, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0559953116857226, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2340580711399281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.799783059376435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3269063921444063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.5660374485631143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4469797379253713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26581090856955725, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.27461151065068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1920932270647936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1646397284152705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0909692537771436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2313364476355972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.831069759698946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36832659014696645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.40703150292536205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.874013859853215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.116605723106189, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.260824798088791, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.63223000602749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.638222102154266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0559953116857226, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2340580711399281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5317197591405485, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.016883379386881225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.3128548154005495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9687967905979082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26581090856955725, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5938225761699614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8113431990561569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4245579992745445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.850207206656535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.031812452677438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.224782750885495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36832659014696645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09401061914119552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1623347604579861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.880497423211365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.260824798088791, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7249283080338633, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.498145023198359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7622583235128664, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2340580711399281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.799783059376435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9112410161327963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.6095591739146515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4469797379253713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3106322439390181, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.27461151065068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1920932270647936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4245579992745445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8767310070729611, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.031812452677438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.224782750885495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.811256731200598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09401061914119552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4543635434941593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.116605723106189, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.260824798088791, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7249283080338633, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.638222102154266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7622583235128664, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2340580711399281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.799783059376435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08865042442034199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.6095591739146515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4469797379253713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26581090856955725, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5209294154446032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1456673957244778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.63432443578856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4599968738917518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.991604424334233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1274702920555154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.551365478195696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3488034501144087, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0050028639289015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.293703015149419, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.2311707773422373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.477586991424519, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5365919159706376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9245274060735804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5369723057184265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3317992619823909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8577787252270839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.563918300543486, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4644508861264325, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3366968355067606, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34524313624148173, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1456673957244778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.63432443578856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4599968738917518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.121247373918292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.022820031596262058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.610173593480188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3488034501144087, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0050028639289015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.645712389136367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.2311707773422373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.477586991424519, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.568387215392104, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40492263168099174, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5369723057184265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.49752388117848084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8577787252270839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.605516723582078, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5230052303810564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3366968355067606, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5209294154446032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1456673957244778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.63432443578856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2150865272533025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.991604424334233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6192813196751124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.551365478195696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8518977437600445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.287952729810227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.374183537745804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9869905350664934, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.477586991424519, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.8828024353548787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.346804347961417, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1445572037008816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3317992619823909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7490374084728044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.563918300543486, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4644508861264325, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3366968355067606, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.29353053343269475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1456673957244778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.63432443578856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0029321237914424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6968501757294514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6192813196751124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.610173593480188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9233032587856798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20161188392130636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9049071884933966, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.060487323412426, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.54418921845963, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3348978706241048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.346804347961417, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1445572037008816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3317992619823909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7490374084728044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.563918300543486, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2312616369281446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4128151480837445, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5205599782051205, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1456673957244778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29779565360137783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31169973344635327, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6968501757294514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6192813196751124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.028623294446529446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3488034501144087, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0050028639289015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.976161860528927, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9634609091908373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.477586991424519, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.429813374006391, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.361776882137621, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1445572037008816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0059889599928711346, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7490374084728044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.563918300543486, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2312616369281446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9722453170535355, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5209294154446032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1456673957244778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8448337975823013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4599968738917518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.991604424334233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28856972826361016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.551365478195696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42626693646846125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7174267612273928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.645712389136367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.2311707773422373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.477586991424519, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.425621034315766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9771214596759329, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5369723057184265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3317992619823909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8577787252270839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.435901507754919, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4644508861264325, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4531031451694536, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.934562441727924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1456673957244778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.63432443578856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4599968738917518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.991604424334233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14718084149533278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.610173593480188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9233032587856798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.287952729810227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.293703015149419, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.2311707773422373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.477586991424519, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.8828024353548787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9245274060735804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5369723057184265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3317992619823909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5769759290289345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.563918300543486, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09947356289459275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5403009089584847, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7132726069296746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1456673957244778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2666189599512523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5976710362353612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.991604424334233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2028346364268802, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49303541081595886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8859710621867162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0050028639289015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.009224283895962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.879608905402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.27445231585313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.425621034315766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04770680200774913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5369723057184265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3317992619823909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8577787252270839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.890669475348245, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4644508861264325, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.11174318776640269, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33747108571852313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1456673957244778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6084801691713864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4599968738917518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3558853850527246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6948339614622241, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.551365478195696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6092414787326479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0050028639289015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2887686183637004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.2311707773422373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.477586991424519, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5365919159706376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9245274060735804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5369723057184265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3317992619823909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8577787252270839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.563918300543486, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4644508861264325, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3366968355067606, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.214421763701245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6645134960914902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11467217242123798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22492914741636538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33763298999693414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20707247182515445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3787976571246363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.905321931757785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7434386992000617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1690482310955095, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3780599144973869, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.029373820390486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2406894799462978, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5146264087753356, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0408661925714566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25311003229544193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18910733138045543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.7128366205433463, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19085728155313722, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25817228475026266, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0740728951174225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37546003280214957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11467217242123798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07783514680577486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33763298999693414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20707247182515445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5246227683502541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.905321931757785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7434386992000617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1690482310955095, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4855013311881486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.029373820390486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2406894799462978, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.32685999818564615, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.585390019556786, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25311003229544193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3576713968939417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.7128366205433463, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19085728155313722, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.49952940068005725, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.214421763701245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10319457023679468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11316281607130545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22185252077819376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33763298999693414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5826880943012033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3787976571246363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.905321931757785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7434386992000617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1690482310955095, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2990595903125999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.029373820390486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2406894799462978, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5146264087753356, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0408661925714566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3542419091607755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18910733138045543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.4554217824459554, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19085728155313722, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.046177976462530745, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5331621332961346, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.352449854808474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03182578924034754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1267135665390886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.49798054827358684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36791007066997194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7332018461517829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06558526572797396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7434386992000617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0558984677791297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3780599144973869, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.029373820390486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08011569783942596, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.000129928779107, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0408661925714566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07456763933960409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7257949095198806, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.7128366205433463, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19085728155313722, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.046177976462530745, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3140955451587184, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47373830781524606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03182578924034754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22492914741636538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33763298999693414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36791007066997194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2473676970742857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4617669378713085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7434386992000617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4470812156089639, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2990595903125999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.029373820390486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0419040936621253, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.11649295074504, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.336614683418451, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4759806672747128, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11426657879907126, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.4554217824459554, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19653006725217828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.046177976462530745, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.214421763701245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6645134960914902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11467217242123798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33142179691439566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33763298999693414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20707247182515445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3725453598365945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.905321931757785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7434386992000617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0558984677791297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3780599144973869, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.575602116561401, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08011569783942596, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5146264087753356, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0408661925714566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25311003229544193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18910733138045543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.7128366205433463, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19085728155313722, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25817228475026266, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.214421763701245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10319457023679468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4271378286674484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22492914741636538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33763298999693414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.860749683670017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39446602822504245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.905321931757785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7434386992000617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4074238030357085, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5381971223000495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.029373820390486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08011569783942596, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8099733299138929, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.336614683418451, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4890488510663964, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18910733138045543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.4554217824459554, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22455513431804808, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5659391811506447, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.214421763701245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3313599327746817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11467217242123798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22492914741636538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33763298999693414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07681678272198084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3787976571246363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18699437389103202, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7434386992000617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1690482310955095, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3780599144973869, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2816130226856988, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2406894799462978, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5146264087753356, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0408661925714566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.22348464092736708, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18910733138045543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.814131110706367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1710441944498921, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.046177976462530745, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.214421763701245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6645134960914902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11467217242123798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4664386922233307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33763298999693414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5503030382974765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3787976571246363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.905321931757785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26151645197995, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0558984677791297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3780599144973869, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6222017748544902, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08011569783942596, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2581572897960105, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.336614683418451, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25311003229544193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1771130505102242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.4554217824459554, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7592418751363436, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4686117606112833, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.502360177954737, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.352449854808474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06262889169326935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1267135665390886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02094468808953337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20692072152698449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7332018461517829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7485863592124945, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7434386992000617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0558984677791297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3780599144973869, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.029373820390486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10760773552686298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8099733299138929, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0408661925714566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07456763933960409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18910733138045543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.7128366205433463, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1896526223144833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25817228475026266, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2095512922849303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0005781770160090682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41028387586937587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.949325458930951, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33763298999693414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36791007066997194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7332018461517829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06558526572797396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7434386992000617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2341661891123517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2990595903125999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.029373820390486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5647719092423449, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4552557176699159, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.336614683418451, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25311003229544193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18910733138045543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.7128366205433463, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19085728155313722, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.046177976462530745, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3560547808490908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2580101252213765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3472375093061704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30792736123475023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5584888397581597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39019888045024564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8429118893307515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5762110476711912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.21523150083385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2714606621608955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20782445444861825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21356902466516117, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5931172792014983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.838525427976899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3464922839399152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.149622784115637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3806556659962592, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.436724118026816, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.051338705040255686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4773881817517378, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6821816343398983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8895629629661947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3472375093061704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7397844870950878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2367780143694233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39019888045024564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8429118893307515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.352170264434938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.21523150083385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38676405366955635, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20782445444861825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0011860336017712747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5931172792014983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.838525427976899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3464922839399152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3098968268701598, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8201070435857049, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.0289940792680476, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.051338705040255686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4116014546726714, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5089792008805387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2580101252213765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7342047961997409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7956019558795796, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5584888397581597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39019888045024564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8429118893307515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5762110476711912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8717438588827133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38676405366955635, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5249576567193279, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0011860336017712747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5931172792014983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.838525427976899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3464922839399152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.149622784115637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.438041288017475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.123325529345488, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0424775706307854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.193418772472957, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3560547808490908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2580101252213765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3472375093061704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30792736123475023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5584888397581597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5686132776062667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8429118893307515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5762110476711912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.9939669571454997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28986451211493336, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20782445444861825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0011860336017712747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5931172792014983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.838525427976899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3464922839399152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7860214670427603, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.438041288017475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.123325529345488, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.051338705040255686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2387906512799527, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7213276101344108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9307001602584708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3472375093061704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30792736123475023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12170910785828792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4254399047852143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8429118893307515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5762110476711912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.924219129484292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38676405366955635, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20782445444861825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0011860336017712747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5931172792014983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7821906039210889, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3464922839399152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7065131038606278, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.438041288017475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.123325529345488, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5487862742205885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1949754369583037, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3560547808490908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2580101252213765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3472375093061704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30792736123475023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5584888397581597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39019888045024564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8429118893307515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5762110476711912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.21523150083385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38676405366955635, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0959715536907455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0011860336017712747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2579329638068992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8615793047398473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3464922839399152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0231823832262394, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.438041288017475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6797434052560627, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.051338705040255686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2387906512799527, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9723311653618874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8036653780660208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3472375093061704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30792736123475023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19905720315733305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39019888045024564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4299738013683185, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5422597541150083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.4999637412441187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38676405366955635, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3081885076036845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0011860336017712747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5931172792014983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.838525427976899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3464922839399152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.789665071083115, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3930680820170026, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.123325529345488, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.051338705040255686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2387906512799527, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3560547808490908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2580101252213765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3472375093061704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30792736123475023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5584888397581597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39019888045024564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8429118893307515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.238935444522699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.21523150083385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.366104776112595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20782445444861825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14172830696185232, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5931172792014983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.838525427976899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3464922839399152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.149622784115637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.438041288017475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.63293998134858, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.051338705040255686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7873626116571701, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2811277430404833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7322978215291882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2715005525393852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.556389061464851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6739870765550806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07426295667063487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6720357109855544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3489991439637603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.008125445521117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7481316492841448, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13860843943723777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2604913858043374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6118460731521097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30568088223942885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.01825269547425945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5681751306363998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6106594632154212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9348648411298357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04454396308797562, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4907417005260433, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7116583754940567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8204136687765118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.243409598219807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.556389061464851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10847597088858318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9408567888595014, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.11474738025046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1323045534930698, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.118262738909948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4057104840550707, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13860843943723777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2604913858043374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6118460731521097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30568088223942885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1210329952965462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7727439804159184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6106594632154212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.36637557566986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5363817493678857, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5723690161477473, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2811277430404833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.918071147034016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.243409598219807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.556389061464851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8452209698415057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07426295667063487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5896588387143614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1323045534930698, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.118262738909948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8987897634447842, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.046761869729021355, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2604913858043374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6118460731521097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30568088223942885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.00011154360603820787, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7727439804159184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06985685306126999, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.36637557566986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04454396308797562, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4907417005260433, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2811277430404833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7322978215291882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3738052153761013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.556389061464851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6739870765550806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3209081604932809, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5602826391986802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3489991439637603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.118262738909948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.209809774636234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16136726332647539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2604913858043374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6118460731521097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30568088223942885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.01825269547425945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3653422035561047, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6291559433573704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5524147364308079, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7374746470590744, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4907417005260433, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4988526656857382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8703648438520268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2715005525393852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.556389061464851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5414265583808237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25037192948893605, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6720357109855544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3489991439637603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.008125445521117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5150664323651668, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13860843943723777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2604913858043374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8461266491496702, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30568088223942885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8720290926929252, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5681751306363998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6106594632154212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9348648411298357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26280823765290584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4907417005260433, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7963755181321992, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7322978215291882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.243409598219807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14202382645610584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8452209698415057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3209081604932809, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5896588387143614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1323045534930698, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.118262738909948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7481316492841448, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13860843943723777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2604913858043374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3434540249978681, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30568088223942885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16316071957593928, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7727439804159184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8644915082354396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.36637557566986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5363817493678857, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2825553139338934, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2811277430404833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7322978215291882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.243409598219807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.556389061464851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8452209698415057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3209081604932809, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5896588387143614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7901808757676961, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2479387826681125, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7481316492841448, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6836136899661632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2604913858043374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.030414807319386283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30568088223942885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.01825269547425945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9625321842312862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6106594632154212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7454223477559122, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5363817493678857, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5834335528405945, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2811277430404833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7322978215291882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7319198190866085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35512760586181735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8452209698415057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25198734917999355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5896588387143614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1323045534930698, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.118262738909948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7481316492841448, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13860843943723777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2604913858043374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6118460731521097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.13729466819684327, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.01825269547425945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7727439804159184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1337748201389068, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.342915798896727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5363817493678857, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.018161732706023, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2811277430404833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7322978215291882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.243409598219807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.556389061464851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8452209698415057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3209081604932809, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5896588387143614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1323045534930698, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.118262738909948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7481316492841448, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13860843943723777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2604913858043374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6118460731521097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30568088223942885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18087517689231256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7727439804159184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6106594632154212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0275759648062093, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.610524260975593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5834335528405945, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2811277430404833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7322978215291882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2715005525393852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.556389061464851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6739870765550806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07426295667063487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6720357109855544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3489991439637603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3759432563715315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7481316492841448, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13860843943723777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.046401300407749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6118460731521097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30568088223942885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2682214498209099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5681751306363998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6106594632154212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9348648411298357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04454396308797562, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7799169135548847, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2811277430404833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7322978215291882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.512607561094599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.556389061464851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8452209698415057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07426295667063487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6720357109855544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1323045534930698, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4650484783742328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7481316492841448, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13860843943723777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7065770617120937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6118460731521097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30568088223942885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3107909033354987, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5681751306363998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6106594632154212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.36637557566986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04454396308797562, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4907417005260433, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2811277430404833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.9998482053169004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.243409598219807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.556389061464851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6191632924172554, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3209081604932809, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2568355291122004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1323045534930698, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9077493382345851, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7481316492841448, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13860843943723777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2237263051515035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8648356091637162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2874650822594356, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7469684715949718, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7727439804159184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6106594632154212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.36637557566986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5363817493678857, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0505220757524913, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2811277430404833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7322978215291882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.243409598219807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3647742134364084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8452209698415057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3209081604932809, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23574484683743868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1323045534930698, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.118262738909948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.344718491325229, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0231029687759003, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2604913858043374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6118460731521097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30568088223942885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3042979720291871, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7727439804159184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15549571183988664, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6232068984957224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5363817493678857, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.726808235474199, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2811277430404833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7322978215291882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.243409598219807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.556389061464851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0089997429929762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3209081604932809, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6720357109855544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3489991439637603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.118262738909948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7416217339474964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13860843943723777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.715936145938844, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6118460731521097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8592785004230663, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.01825269547425945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7727439804159184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6106594632154212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.36637557566986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5363817493678857, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5834335528405945, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2811277430404833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7322978215291882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.243409598219807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.556389061464851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8452209698415057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8386867720303095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5896588387143614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1323045534930698, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.118262738909948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7481316492841448, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13860843943723777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2604913858043374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5789354749662732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30568088223942885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.219293362162049, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7727439804159184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6106594632154212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.36637557566986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5363817493678857, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5834335528405945, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2811277430404833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7322978215291882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2715005525393852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.556389061464851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6739870765550806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07426295667063487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6720357109855544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3489991439637603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.008125445521117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7481316492841448, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8731235047026307, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2604913858043374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6118460731521097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30568088223942885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.01825269547425945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5681751306363998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8994289053947759, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9348648411298357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04454396308797562, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4907417005260433, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6758751513457426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8259012649245879, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36785245574857395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.556389061464851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5096692775523108, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3209081604932809, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49161044988039904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1323045534930698, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.118262738909948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7481316492841448, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13860843943723777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9164228020731653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6118460731521097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30568088223942885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.01825269547425945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3542848738030482, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6106594632154212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.36637557566986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5363817493678857, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5834335528405945, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8951978597100474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12139894736236645, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2715005525393852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.556389061464851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6426744816622705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07426295667063487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6720357109855544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3489991439637603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.008125445521117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7481316492841448, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13860843943723777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7246216160889878, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6118460731521097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1165433752215177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.01825269547425945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40781637036384827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6106594632154212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9348648411298357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27032992903149056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4907417005260433, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3844393121751788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1933155530598816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2715005525393852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47362751564798267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6739870765550806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07426295667063487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21092092369517967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7832551485326695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5025452319934898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7481316492841448, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13860843943723777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2604913858043374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6118460731521097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30568088223942885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.01825269547425945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5681751306363998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6106594632154212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9348648411298357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.36737403151223014, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4907417005260433, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1232265804460704, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7322978215291882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2715005525393852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.365783257180841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8452209698415057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07426295667063487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5896588387143614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.89293625613324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4627924903019456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.896631745028688, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13860843943723777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2604913858043374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17241600072407115, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30568088223942885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.01825269547425945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5681751306363998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.036431378582408414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9348648411298357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12958271752932576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4907417005260433, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.145133486928437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5958080820548834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5228384903974845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6093392347561244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4012056805787447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7903847929277455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34378632694873423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.693644654954256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5636997647857087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.57407694770204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3622313865613362, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6501530053998318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4618577199602796, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0845346628159476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.00508872502010696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6365730609738995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.989808299320177, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5718297442908318, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1302703257604663, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7409356447155615, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.247978365742109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.410659651034662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5228384903974845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6093392347561244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4012056805787447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40526459560639605, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43686670772340164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0738375997541154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17945946255876966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.57407694770204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3622313865613362, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6501530053998318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6889438443623503, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0845346628159476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.00508872502010696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3062679418801078, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7838871236581095, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4836301142951922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9973483680169009, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25994490130797043, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17548955759693863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.535403955252699, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5228384903974845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6093392347561244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4012056805787447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30387070514632747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4752950439332322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3668993000010774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5636997647857087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.57407694770204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3622313865613362, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6501530053998318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6889438443623503, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0845346628159476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.00508872502010696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6365730609738995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.989808299320177, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5718297442908318, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1302703257604663, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7409356447155615, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.145133486928437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5958080820548834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5228384903974845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.093306668727492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4012056805787447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3357299866888179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34378632694873423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.693644654954256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17945946255876966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.57407694770204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3622313865613362, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6501530053998318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4285008917253729, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0845346628159476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.00508872502010696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.332245118796452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.473719328166816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5718297442908318, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1302703257604663, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7409356447155615, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.247978365742109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9383846059576646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5228384903974845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6093392347561244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4012056805787447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07978892974514007, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.693644654954256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1452386809492443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.57407694770204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3622313865613362, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6501530053998318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4618577199602796, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0845346628159476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.00508872502010696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1256149406682034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1586956086111937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4836301142951922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4944386026395045, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25994490130797043, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.247978365742109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8401332744553405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5228384903974845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0018037753566529, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4012056805787447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3357299866888179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.697248953829509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0738375997541154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17945946255876966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.273704277658891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7422176193079397, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6501530053998318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0889671435305737, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0845346628159476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7174392955687987, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0181050549329855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1861344554665116, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7132656759291545, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1302703257604663, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25791010222381905, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.247978365742109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5958080820548834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7861026554294246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6093392347561244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4012056805787447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7903847929277455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5620589243609442, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.043552797096177986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5636997647857087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.57407694770204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3622313865613362, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6501530053998318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26168724715140707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0845346628159476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.00508872502010696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0181050549329855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8764624238616452, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5718297442908318, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4498473532676261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25994490130797043, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.145133486928437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5958080820548834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5228384903974845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2351451362344472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.731906042095804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7903847929277455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34378632694873423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.693644654954256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1470934290175583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.57407694770204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3622313865613362, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6501530053998318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4618577199602796, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0845346628159476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6106686322245608, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.358068184321866, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.989808299320177, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5718297442908318, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1302703257604663, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7409356447155615, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02067820797836828, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.535403955252699, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3656669571802444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6093392347561244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4012056805787447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3357299866888179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34378632694873423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.858100096782751, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5636997647857087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5572518753410092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3622313865613362, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6501530053998318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3704671430157632, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0845346628159476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23767203667744366, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0181050549329855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.989808299320177, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7753243366029827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1302703257604663, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25994490130797043, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.247978365742109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.535403955252699, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5228384903974845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7736824499103014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4012056805787447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3357299866888179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34378632694873423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0738375997541154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17945946255876966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.57407694770204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3622313865613362, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6501530053998318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6889438443623503, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0845346628159476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.00508872502010696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0181050549329855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1861344554665116, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3213276445764721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1302703257604663, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.238272185978658, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.247978365742109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.535403955252699, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5228384903974845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4427953778818559, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4012056805787447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2918597804447085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08052263010119143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0738375997541154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17945946255876966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.57407694770204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3622313865613362, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6501530053998318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4618577199602796, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2912266249522837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8306136828227381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6365730609738995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.989808299320177, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21269110149552883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1302703257604663, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7409356447155615, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.145133486928437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5958080820548834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9397228311209824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6093392347561244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6945657193262782, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7903847929277455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34378632694873423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8273509606907563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07674787024762553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.57407694770204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3622313865613362, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6501530053998318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4618577199602796, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0845346628159476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.00508872502010696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.144091959570475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.989808299320177, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5718297442908318, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1302703257604663, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7409356447155615, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.247978365742109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5958080820548834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5228384903974845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6093392347561244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.09353091011638, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3357299866888179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34378632694873423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.693644654954256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17945946255876966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.57407694770204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9137965802739516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7673268959317671, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07526885218982848, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0845346628159476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.00508872502010696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.106612731021899, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1861344554665116, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13737623545292044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1302703257604663, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25994490130797043, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41932996691070945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17520704866468112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2248779721049883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5762050076524201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.028770627768796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7964955021491849, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4835860296971806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6356495428239304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31769149662671836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.5351161628867844, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0995763964279415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2872059945698682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.164549463043213, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.38800178677669517, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5208222265783945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0522476203996638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.885789014692116, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33675214532791853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.005639415337546194, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.258171862655263, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6054693792967065, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.049338343249983124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39468496666954933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3607583149671454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.028770627768796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.38344449527614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9505233286645947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1170067691409933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26264944516403843, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.435999815234877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1292977566975949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38812107539302454, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.164549463043213, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.38800178677669517, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5208222265783945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.014071496269623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.885789014692116, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33675214532791853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.36793825225655385, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4798004129058318, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6054693792967065, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17520704866468112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6950925307388129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4374078327257556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5079294388537354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0260388722925131, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2268430718330678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3709614972765218, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26264944516403843, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.435999815234877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27767047945120166, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05524467847521097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.164549463043213, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.38800178677669517, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5208222265783945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5890780872105998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.885789014692116, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33675214532791853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8020614093839975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.274096430507282, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4716047925403669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17520704866468112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39468496666954933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3227286855794266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4936884205947685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7964955021491849, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17798552628154352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6356495428239304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9214883408545647, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.435999815234877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1292977566975949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9870192948419336, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.164549463043213, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.53597208223422, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5208222265783945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6073870493107466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.885789014692116, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33675214532791853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.36793825225655385, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.274096430507282, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08111932671889494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.218324873808088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4916580910933366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4374078327257556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.028770627768796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.38344449527614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2268430718330678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6356495428239304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26264944516403843, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.0553459935378133, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27767047945120166, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4491807601061132, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.4688443455088684, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.38800178677669517, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5208222265783945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.312972871005039, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.885789014692116, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33675214532791853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8020614093839975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.258171862655263, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3950901098683921, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9440785595106995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39468496666954933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3227286855794266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.660191677709394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7964955021491849, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4835860296971806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3720011345292493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4036872246024354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.435999815234877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1292977566975949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05524467847521097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2500847486670685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.16933265657693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5208222265783945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.958038518005166, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.885789014692116, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33675214532791853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.36793825225655385, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.91690753403931, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5145685900100806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.541842700994857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39468496666954933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3227286855794266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.660191677709394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7964955021491849, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4835860296971806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7559050104504086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4036872246024354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.435999815234877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1292977566975949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.17889774487875792, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1052685483973903, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.225316523317205, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5208222265783945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1406861760284615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.885789014692116, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2764889280984364, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.36793825225655385, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.274096430507282, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41932996691070945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8348257480067403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05407604156125445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3227286855794266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2309183318624948, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7964955021491849, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.049678591837028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6356495428239304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5139034852209626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.5351161628867844, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1292977566975949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6791629925279657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.164549463043213, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9126206973214335, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5208222265783945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0522476203996638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.885789014692116, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33675214532791853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.36793825225655385, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.258171862655263, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.93404108993376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.226606421765649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.987041855127452, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0277943464583454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8162732951121856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1326914920754043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5877258562862235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1989058701979811, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5540883872007061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.199723760491901, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.438502095915999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7536350076764335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49021430916162934, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.48955025661858415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7649477108315188, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.42498360108761424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3135852761366039, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5184381171219618, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17256192990639851, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.521910875674032, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.93404108993376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1412231494251408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.987041855127452, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1602511116015324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8162732951121856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1326914920754043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5877258562862235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9399324276927863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.86796768886792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23805523478303248, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.5276541248447386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7536350076764335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.576744596727319, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.004845885593715876, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9231376450823892, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.42498360108761424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3135852761366039, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5184381171219618, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17256192990639851, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.405496066602207, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15044440478171106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.343619232212887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.987041855127452, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0277943464583454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8162732951121856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1326914920754043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5877258562862235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1989058701979811, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.49911040962132236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.199723760491901, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.687965585851731, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7536350076764335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2913716001032213, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.48955025661858415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9231376450823892, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.42498360108761424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3135852761366039, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5184381171219618, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17256192990639851, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.521910875674032, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.93404108993376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1456673957244778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1048332303157244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0277943464583454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4344378403632789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1326914920754043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5877258562862235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1989058701979811, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5540883872007061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.26113798713692, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.5276541248447386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7536350076764335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49021430916162934, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6432224393205432, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.49559706975577345, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.029140844746069, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5682326170882745, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8137242943361305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17256192990639851, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.521910875674032, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.93404108993376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1456673957244778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3450196448319742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1841917948712537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8162732951121856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1326914920754043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8199644217430593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.076862606381914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5540883872007061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.718638020180783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.438502095915999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7536350076764335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49021430916162934, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08028861478420413, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7649477108315188, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.42498360108761424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3135852761366039, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5184381171219618, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34686189966490355, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.521910875674032, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.93404108993376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.226606421765649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.987041855127452, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0277943464583454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8162732951121856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8854503424417784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5877258562862235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1989058701979811, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.49911040962132236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.199723760491901, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.430662848596821, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7536350076764335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49021430916162934, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8246193219487944, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7649477108315188, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.42498360108761424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3135852761366039, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5184381171219618, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4505366801190831, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.521910875674032, enabled: true}
species:
  - id: 98
    best_fitness: 15.97167010975198
    last_improved: 95
    created: 65
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024]
    representative:
      id: 9906
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.27461151065068, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.36992548665345626, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.372430762085584, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.15752995919820356, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.4024127214861433, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.224782750885495, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.2651687307285657, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.09401061914119552, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.205434236873342, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.199851859357217, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.4917483398331894, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.8134391560111314, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.343298763792577, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5476300429658503, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.05022596734909, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.5317197591405485, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.14217599968799674, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 4.6095591739146515, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.4469797379253713, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.26581090856955725, enabled: true}
  - id: 118
    best_fitness: 12.969997363880498
    last_improved: 93
    created: 80
    members: [10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033]
    representative:
      id: 9918
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.04918645403485167, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7865783463590044, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.63432443578856, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4599968738917518, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.991604424334233, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.14735229235986907, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.551365478195696, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3488034501144087, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0050028639289015, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4173549518781887, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.2311707773422373, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.3046409847812754, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.425621034315766, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.4576210021451053, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5369723057184265, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.3317992619823909, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.8577787252270839, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 5.448930835561194, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.011388864601490634, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.5873718168914284, enabled: true}
  - id: 120
    best_fitness: 14.279964457464326
    last_improved: 85
    created: 80
    members: [10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044]
    representative:
      id: 9944
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.49448505609891946, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.053198546049854, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.41028387586937587, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.1267135665390886, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.22548505019796927, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.20707247182515445, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2424554254912819, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0547101228996523, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7434386992000617, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.1690482310955095, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.3780599144973869, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.7310084044622386, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2406894799462978, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5146264087753356, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.0408661925714566, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.07456763933960409, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.18910733138045543, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.7128366205433463, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7799227049198854, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.25817228475026266, enabled: true}
  - id: 131
    best_fitness: 5.491251462413319
    last_improved: 93
    created: 90
    members: [10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052]
    representative:
      id: 9949
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7598720410802519, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9692538266906736, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.3472375093061704, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.30792736123475023, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5584888397581597, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.39019888045024564, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8429118893307515, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.0799346516837558, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -4.21523150083385, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.544818091129071, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.34538682185222486, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.0011860336017712747, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5931172792014983, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.838525427976899, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8128647611075639, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.80180552773107, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.438041288017475, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.123325529345488, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.051338705040255686, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.58849914656458, enabled: true}
  - id: 132
    best_fitness: 9.984134411046693
    last_improved: 99
    created: 91
    members: [10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072]
    representative:
      id: 9955
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.2811277430404833, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.7322978215291882, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2715005525393852, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.556389061464851, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6739870765550806, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.07426295667063487, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6720357109855544, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3489991439637603, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.008125445521117, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.7481316492841448, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.13860843943723777, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.2604913858043374, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6118460731521097, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.30568088223942885, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.01825269547425945, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5681751306363998, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6106594632154212, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.9348648411298357, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.04454396308797562, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.4907417005260433, enabled: true}
  - id: 133
    best_fitness: 9.46077048715298
    last_improved: 96
    created: 93
    members: [10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085]
    representative:
      id: 9967
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.8639939848294211, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.5009331322700556, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.5228384903974845, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.7395487075517568, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.310026574445784, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7903847929277455, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1905776448238488, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.7710541846015273, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.05115583040826488, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.57407694770204, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.1985105494836379, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6501530053998318, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.275283376163845, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.9338535899956155, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.00508872502010696, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.2590429777295187, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.4358533367871513, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.4836301142951922, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.1302703257604663, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0100248224388166, enabled: true}
  - id: 134
    best_fitness: 3.9442190715757177
    last_improved: 99
    created: 93
    members: [10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093]
    representative:
      id: 9976
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.41932996691070945, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.17520704866468112, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2248779721049883, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4374078327257556, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.028770627768796, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.7964955021491849, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5799196662906262, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6356495428239304, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4036872246024354, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -4.163980674438483, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5595257447609714, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.05524467847521097, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.164549463043213, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.48695553102843714, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5208222265783945, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3783312583538757, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.885789014692116, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.33675214532791853, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.36793825225655385, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.019027140218924, enabled: true}
  - id: 135
    best_fitness: 3.7543228090625727
    last_improved: 98
    created: 93
    members: [10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9988
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.93404108993376, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.138580078991549, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.987041855127452, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9268377057671457, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8162732951121856, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.1326914920754043, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5877258562862235, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1989058701979811, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7536425072208632, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -4.199723760491901, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.3089923061864988, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.7536350076764335, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.49021430916162934, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.4598322868887192, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7649477108315188, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.42498360108761424, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.3135852761366039, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.20161662358449833, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.17256192990639851, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.521910875674032, enabled: true}
champion:
  fitness: 15.97167010975198
  generation: 95
  genome:
    id: 9520
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.27461151065068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8113431990561569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4245579992745445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.850207206656535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.031812452677438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.224782750885495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36832659014696645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09401061914119552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5675371963036542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.880497423211365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.260824798088791, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7249283080338633, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.638222102154266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7622583235128664, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2340580711399281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.799783059376435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.016883379386881225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.6095591739146515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4469797379253713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26581090856955725, enabled: true}
history:
  - [0, 0.5253676005308474, 0.005400590602436051, 0.05226355683017044, 0, 10, 4, 6, 20, 0]
  - [1, 0.9199234352114717, 0.0763840656243142, 0.20422256519719906, 0, 196, 3, 6, 20, 0]
  - [2, 6.378025382060171, 0.18737079665877882, 0.669205413568814, 0, 201, 1, 6, 20, 0]
  - [3, 6.378025382060171, 0.21527771617749838, 0.6769894164606696, 0, 300, 1, 6, 20, 0]
  - [4, 6.378025382060171, 0.25065201062886466, 0.714572406625101, 0, 400, 1, 6, 20, 0]
  - [5, 6.378025382060171, 0.21593942863492468, 0.7708545401012739, 0, 500, 2, 6, 20, 0]
  - [6, 6.378025382060171, 0.23428066318715962, 0.7449099388886741, 0, 600, 3, 6, 20, 0]
  - [7, 9.382129038045644, 0.6193877585547566, 1.5126595934485827, 0, 782, 5, 6, 20, 0]
  - [8, 9.64754090907335, 1.396170822197896, 2.4826524954549494, 0, 855, 4, 6, 20, 0]
  - [9, 10.515916250014712, 1.2810888063398864, 2.318474356665779, 0, 972, 3, 6, 20, 0]
  - [10, 12.680740833590082, 1.4470799189744314, 2.8756252930346275, 0, 1052, 2, 6, 20, 0]
  - [11, 13.587008556600518, 0.9849863814892429, 2.3675591954042052, 0, 1118, 5, 6, 20, 0]
  - [12, 13.587008556600518, 0.9949788794944849, 2.318323111215204, 0, 1200, 5, 6, 20, 0]
  - [13, 13.587008556600518, 1.1219196058989436, 2.363970824695752, 0, 1300, 6, 6, 20, 0]
  - [14, 13.587008556600518, 1.0876042573603224, 2.504542232060382, 0, 1400, 5, 6, 20, 0]
  - [15, 13.587008556600518, 1.393681412856194, 2.7230723883598262, 0, 1500, 7, 6, 20, 0]
  - [16, 13.587008556600518, 1.576791308728884, 2.9216723726388243, 0, 1600, 8, 6, 20, 0]
  - [17, 13.587008556600518, 1.3381760903346553, 2.7309399404975103, 0, 1700, 8, 6, 20, 0]
  - [18, 13.587008556600518, 1.3482772812688786, 2.6186808007642957, 0, 1800, 13, 6, 20, 0]
  - [19, 13.587008556600518, 1.6893365921876, 3.2198235408345823, 0, 1900, 13, 6, 20, 0]
  - [20, 13.587008556600518, 1.1486764516459858, 2.439382506183082, 0, 2000, 8, 6, 20, 0]
  - [21, 13.587008556600518, 1.3055833296722454, 2.6520676337455162, 0, 2100, 13, 6, 20, 0]
  - [22, 13.587008556600518, 1.2217447333386189, 2.3626247912303255, 0, 2200, 10, 6, 20, 0]
  - [23, 13.587008556600518, 1.4388052768135102, 2.6844729241296914, 0, 2300, 8, 6, 20, 0]
  - [24, 13.587008556600518, 1.5164893079571586, 2.8504955279576123, 0, 2491, 9, 6, 20, 0]
  - [25, 13.587008556600518, 1.5473983307089463, 3.103037090821049, 0, 2558, 7, 6, 20, 0]
  - [26, 13.587008556600518, 2.2126965550943094, 3.2948520307807296, 0, 2679, 10, 6, 20, 0]
  - [27, 13.587008556600518, 1.7500333170746978, 3.153704034111755, 0, 2777, 9, 6, 20, 0]
  - [28, 13.587008556600518, 1.6391715721066549, 2.9666647012738925, 0, 2820, 9, 6, 20, 0]
  - [29, 13.957585022904757, 1.7684473871791846, 3.2066793267432323, 0, 2951, 9, 6, 20, 0]
  - [30, 13.957585022904757, 1.7554984790455384, 3.2416178709844488, 0, 3035, 9, 6, 20, 0]
  - [31, 13.957585022904757, 2.1602064075510854, 3.479889044536892, 0, 3122, 8, 6, 20, 0]
  - [32, 13.957585022904757, 1.564294857683887, 3.122679218309418, 0, 3240, 10, 6, 20, 0]
  - [33, 13.957585022904757, 1.7282509643498014, 2.920425678675426, 0, 3342, 10, 6, 20, 0]
  - [34, 13.957585022904757, 1.3969744602313645, 2.6654974333016037, 0, 3417, 10, 6, 20, 0]
  - [35, 13.957585022904757, 1.7734269800909461, 2.9534498397231332, 0, 3533, 9, 6, 20, 0]
  - [36, 13.957585022904757, 1.801557134011554, 2.944695530773387, 0, 3623, 7, 6, 20, 0]
  - [37, 13.957585022904757, 1.787197017403313, 2.9744420207551094, 0, 3721, 8, 6, 20, 0]
  - [38, 13.957585022904757, 1.6733408685408577, 2.8038534137613116, 0, 3822, 8, 6, 20, 0]
  - [39, 13.957585022904757, 2.1204254696378153, 3.5434902933649997, 0, 3912, 8, 6, 20.01, 0.01]
  - [40, 13.957585022904757, 1.6342778792063684, 3.0885095516523386, 0, 4022, 6, 6, 20, 0]
  - [41, 13.957585022904757, 1.6553090513622615, 3.1673784633221165, 0, 4110, 8, 6, 20, 0]
  - [42, 13.957585022904757, 1.9658235476985542, 3.184050474109737, 0, 4215, 8, 6, 20, 0]
  - [43, 13.957585022904757, 1.1595763850786247, 2.5605912938791793, 0, 4300, 8, 6, 20, 0]
  - [44, 13.957585022904757, 1.2874008703634376, 2.687160402254988, 0, 4400, 7, 6, 20, 0]
  - [45, 13.957585022904757, 1.5960723366183305, 3.0290096127655532, 0, 4500, 8, 6, 20, 0]
  - [46, 15.243196254357025, 1.769870321364663, 3.5226398261164187, 0, 4670, 8, 6, 20, 0]
  - [47, 15.243196254357025, 1.6403207617918716, 3.2678355094081537, 0, 4744, 9, 6, 20, 0]
  - [48, 15.243196254357025, 1.892476650178458, 3.202299139916059, 0, 4840, 8, 6, 20, 0]
  - [49, 15.243196254357025, 1.879807613361742, 2.9811246213147506, 0, 4921, 8, 6, 20, 0]
  - [50, 15.243196254357025, 1.401247790791288, 2.9127705125151313, 0, 5032, 8, 6, 20.01, 0.01]
  - [51, 15.243196254357025, 1.8105610181504204, 3.339809966977595, 0, 5145, 8, 6, 20, 0]
  - [52, 15.243196254357025, 1.576972928020654, 3.175832860281637, 0, 5234, 11, 6, 20, 0]
  - [53, 15.243196254357025, 1.7076710205524535, 3.0945695268264863, 0, 5318, 8, 6, 20, 0]
  - [54, 15.243196254357025, 1.4812491123383043, 3.095154441440236, 0, 5431, 11, 6, 20, 0]
  - [55, 15.243196254357025, 1.6595250168232092, 2.955821464540113, 0, 5511, 12, 6, 20, 0]
  - [56, 15.243196254357025, 2.1615384901959196, 3.543654769484188, 0, 5632, 10, 6, 20, 0]
  - [57, 15.243196254357025, 2.249257305072403, 3.7072961764573344, 0, 5723, 11, 6, 20, 0]
  - [58, 15.243196254357025, 1.6854305374527632, 3.382386610342434, 0, 5820, 15, 6, 20, 0]
  - [59, 15.243196254357025, 1.7897644388185228, 3.338339639724846, 0, 5918, 9, 6, 20, 0]
  - [60, 15.243196254357025, 1.3297676180004896, 2.971948513108693, 0, 6018, 9, 6, 20, 0]
  - [61, 11.892748917125262, 1.9010953900043643, 3.1134399969701363, 0, 6100, 11, 6, 20, 0]
  - [62, 13.757702393046383, 2.368033896429294, 3.2917743836793836, 0, 6241, 9, 6, 20, 0]
  - [63, 13.757702393046383, 1.8221681188854582, 2.9707178282324085, 0, 6331, 9, 6, 20.01, 0.01]
  - [64, 13.757702393046383, 1.8300221490329678, 3.031142322709487, 0, 6424, 7, 6, 20, 0]
  - [65, 13.757702393046383, 1.9499054297004532, 3.3515125410205617, 0, 6528, 8, 6, 20, 0]
  - [66, 13.757702393046383, 1.6309515291455952, 3.123517723445386, 0, 6620, 10, 6, 20, 0]
  - [67, 13.757702393046383, 1.8777925568391938, 3.012864968250475, 0, 6700, 7, 6, 20, 0]
  - [68, 13.757702393046383, 1.4412935957855757, 2.7916742378986203, 0, 6800, 7, 6, 20, 0]
  - [69, 13.757702393046383, 1.8595263516742389, 2.9166405290687494, 0, 6900, 8, 6, 20, 0]
  - [70, 13.757702393046383, 2.0210829865428828, 3.1690645719123505, 0, 7000, 10, 6, 20, 0]
  - [71, 14.032156491356812, 1.9795274776570264, 3.458732152801407, 0, 7106, 11, 6, 20, 0]
  - [72, 14.032156491356812, 2.2088183914212416, 3.560234884148154, 0, 7200, 12, 6, 20, 0]
  - [73, 12.874185603620765, 1.9970947923095304, 3.3060791079085643, 0, 7343, 10, 6, 20, 0]
  - [74, 12.874185603620765, 1.6807041327522898, 2.879124943608503, 0, 7418, 9, 6, 20.01, 0.01]
  - [75, 12.874185603620765, 1.8679104605302703, 2.9939234947049957, 0, 7528, 9, 6, 20, 0]
  - [76, 13.621372223374502, 2.053891609674471, 3.444324844247556, 0, 7620, 10, 6, 20, 0]
  - [77, 15.046019064482474, 2.415487749184205, 3.541966995173798, 0, 7741, 8, 6, 20, 0]
  - [78, 15.330027737979837, 2.0671725897648168, 3.599816054870994, 0, 7822, 8, 6, 20, 0]
  - [79, 15.330027737979837, 2.2565043123965816, 3.5625053751599833, 0, 7928, 10, 6, 20, 0]
  - [80, 15.330027737979837, 1.6759987554624731, 3.259845894772163, 0, 8031, 11, 6, 20, 0]
  - [81, 15.330027737979837, 1.6746653786650236, 3.094672656898594, 0, 8120, 12, 6, 20, 0]
  - [82, 15.330027737979837, 1.9353783811107705, 3.445211067923068, 0, 8217, 11, 6, 20, 0]
  - [83, 15.330027737979837, 1.4741632863899279, 3.0088244608849988, 0, 8316, 8, 6, 20, 0]
  - [84, 15.330027737979837, 1.6961955504299826, 3.453565625943577, 0, 8419, 8, 6, 20, 0]
  - [85, 15.330027737979837, 2.0273681640570675, 3.5492133238015864, 0, 8517, 9, 6, 20, 0]
  - [86, 15.330027737979837, 2.318754192075928, 3.83054872800192, 0, 8607, 12, 6, 20.01, 0.01]
  - [87, 15.330027737979837, 1.8363825905362148, 3.35456081642201, 0, 8700, 8, 6, 20, 0]
  - [88, 15.330027737979837, 1.6503777513076, 3.279050482657881, 0, 8800, 9, 6, 20, 0]
  - [89, 15.330027737979837, 1.8768351275958388, 3.224987959911878, 0, 8900, 8, 6, 20, 0]
  - [90, 15.330027737979837, 2.117154398295453, 3.679926640832228, 0, 9000, 7, 6, 20, 0]
  - [91, 15.330027737979837, 2.277349257670899, 3.603393573536679, 0, 9100, 8, 6, 20, 0]
  - [92, 15.330027737979837, 2.225059450234534, 3.597249546825349, 0, 9200, 7, 6, 20.01, 0.01]
  - [93, 15.330027737979837, 1.4693634675134768, 3.2408636244444144, 0, 9300, 10, 6, 20.04, 0.05]
  - [94, 15.330027737979837, 1.9317963089718773, 3.2621788964590595, 0, 9400, 14, 6, 20, 0]
  - [95, 15.97167010975198, 2.0327546820211997, 3.63504403532894, 0, 9520, 12, 6, 20.01, 0.01]
  - [96, 15.97167010975198, 1.5978207893467755, 3.062900678037346, 0, 9600, 9, 6, 20, 0]
  - [97, 15.97167010975198, 1.8790010263699426, 3.181285368777385, 0, 9700, 10, 6, 20, 0]
  - [98, 15.97167010975198, 2.064188702657297, 3.3862159407765677, 0, 9800, 10, 6, 20, 0]
  - [99, 15.97167010975198, 1.7175900733699367, 3.0376095663634657, 0, 9900, 10, 6, 20, 0]
# checksum a29ac0fb36a7b1d6
