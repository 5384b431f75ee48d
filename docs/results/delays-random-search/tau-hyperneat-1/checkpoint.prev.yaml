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
  selection: random_search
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

rng: 3475158355599100979 8586733633290414398 5791906237848488678 3546524537771860699 4245873308983899775 14279623318875721711 15004087925760766794 18231479757406275633 9224761475248597651 13220505384930312807 15479087733334798112 10617909522371259864 5829446971264077791 11221692392565137836 11305234034570345700 11932275913727912102 17842503172499413536 13959051505673236610 13457858872940472793 6253907656527866882 5339232546149000191 6713737000579026739 17510732164317730511 5195070024360093770 896481725941592687 13343515544881696787 16841178693319670926 6173960197042084368 10750012095829979003 16735548918730561095 4396754013101933515 15135708635888542139 12620940228821212047 10628216985023098766 13066544066114288064 626933148993821812 16140721026807614055 245779226269092665 6196783025495030085 13057312382353119717 5753008412607085841 11638573227653608116 2106331887830200483 10292740129052787666 8197566586326538304 3161315214176076252 898078750719900396 6045803100502573257 12225813009159305482 3567416997670712085 15702076037776836278 8289293672060023104 2040448166638264628 17977308338784470559 9837940992222893085 16013419186206760139 5622708524156299249 3347050292118078515 1620269833951832209 18056077526387451588 13802930480222566065 8815568610668657217 12042948071757932695 11605206267930800788 17250078696426024692 4917695134656381718 13959434097744962610 18294298000070939676 9497782954669840457 3028237344548895204 951604534821994286 16349089009593391627 137300786125861197 2891554936077364146 12441782615857387168 2075098336104276486 9123450005920988522 11384637676710009724 12169732521702488381 2476682556047281554 3027945680992224711 16907083459226530047 2355465446663060015 14929252289052959433 2339949417892856211 4141068125446582895 4368753137262715118 17181703788865941235 8220977271632425382 17158730021945055369 7436399760502924181 7148086975444518355 6376412963322936376 15303584976180698842 696235849172056231 7354416667895306093 3976890390768362427 4173973978340247888 8612127837623651232 17620009891417563489 3826972741502910408 10433888317706945704 14025170009592182879 11790099194738823085 39880633790831111 16426240994795869606 3400544338071999844 2299288536496464656 7952134281848181734 16330670663084092661 14977837951150961447 7199214101851813792 17634764209721312504 4133027915523601314 7794084720090659706 9838565488149567698 5923802381701562192 2165066185418276085 13863026644016620173 5010723853402015813 10697358802743501685 9235459436429011871 4023164470853031504 9203828124320410307 5142281290345966951 7935497218023692101 3030117891856405975 18185959600909188250 11887705695204674641 16998711998932752753 18058503733229709157 7197411589876184656 10285793068394855196 2141542256771302852 16835368427031730875 3384097250660807018 8488391654377669481 14137528757678100724 16288413153204880670 12733429303169560784 18104612760318858640 9508705405465560501 15826810513697361873 327231087567774215 8421852428775721890 5339548276801948419 18164685514244810674 10529306750990795192 7653005842418163891 985120281076332355 5622993152410276068 3850539334288567094 1081723252624669354 5614618915335240771 7199055625835694081 35566698549512543 12182506277503058995 15535647243091223090 4113780271264856506 16826630820883765331 15867502853793208957 13928214455793773526 3923786352233696357 1082139179315108637 11836917205186200774 10612099868115754622 8815158620909740909 12035802767273350074 10745508402874883820 9725290947039054938 17811500650828207922 9400946581498282782 3994312287779883897 6154388097833032884 10502538300445813317 12378466301530984955 8511271188946932470 15831679313858065193 13660003080422731514 10217179897805912557 9694174444146466724 2598916329110351382 12142558808924066138 2940876791490584577 8104001180954835872 10340597332038474127 889974943804595155 6866572833124642426 11019242813916121964 9236775031330387572 14632419399595076529 14979217005770434701 270629036126105044 6574696327367755079 15107305047766261833 275277257832768140 2907834057975424698 14489119501230620323 6228734250764762343 5762878413805730011 11200679142152696749 1435717629112561168 2310797209652873550 7671440073545896504 5148393119174276074 9050958776790572475 8883942022118496754 5883787173720058492 6234987669565140342 2190102932546540212 12507334526884281498 5721284034109841413 4928312612244206060 8334898085181372220 7326978763243213184 12075887047097204420 8013972812467878578 11037487818011707479 8693659452285441072 11768926495698132768 1771064539498477052 1272807190929757068 6580904161832842180 3710921641518137628 14363818947088285672 16925710366924260432 2146090260082396565 1695190665046731969 7230441456687222881 5910780865213321482 5473519511808858694 7649194967098945316 7600853596885594152 6570961553471946401 18440102057145568760 7569714619202714098 7401155632647984902 880900617580493190 1842550053945835881 16725038436850956408 7333957021985791084 523333170324997915 6602293056724014744 16335757239384062255 3007447966312261057 5816708486212151545 9287252911771086073 6988758060629884376 9671634868117276534 4030423700021296502 3113759268636857831 9460161011721773203 262955989139684952 4441800607888514166 18330122198876577409 13351513113908566877 639096632572495878 15049270786985231123 16371494799766805344 7356619739993243970 2473318304107148343 1127076406219211902 892709205216700802 14136360833293001915 335049650056220277 8170843258901452077 271537345773410114 11049478337087341141 6340864739410182049 7913026974432981874 6191315037860460684 15499106345139330418 306562233549295553 16971162416964918717 17382010352081294092 3016687265779841390 1482856005377254291 4756668989962150791 4766247119186993237 10730762182598954847 18348476254598955382 11126833891394537517 3046277415979828765 155789705271761810 16324741307445246890 18130117764652041960 5255461558825355573 16146464543891556852 11095013668724651724 11080514361225149759 14383591019970922833 3824273280995899170 5169111390488625431 23573815100038678 6811868567049323945 17504086077023198314 10001289169016280265 8174651903424056302 8175585770149311388 13643557463447587355 2464107539705666717 2756848862171759759 11990773726683337081 6278885286296807666 7453460886115990072 436426343737610469 4651703637567147365 14191373425277487906 8361023889340856930 6827221945654800074 9025777990085397650 13750333967643252399 104
next_genome_id: 10000
next_species_id: 78
threshold: 6
innovations:
  next_node: 9
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19]]
  splits: []
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31862580864611645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.641384031090181, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7761529678046681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8925668212271274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31091673505806794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21640674051154907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8083990431863941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7339127825466019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6770737664039714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4594974936486207, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23131333075672056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8448248553885505, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9932699730057193, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07554485778476483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07452312371092851, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9285435446536137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7829215411493067, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5178567625677228, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9067617771349705, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07724807986222637, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4675648864623614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11874613029685932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9000606482324014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9187352604134778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7952384336756755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26691401484822275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8557927174808451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7927423042490755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5517291667637509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34207137443444857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2483825398988555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6898258673630016, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3960236517064164, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03619568815867091, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8557104307736851, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15786028196573754, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49171524896255536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37251416632166734, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3036796775789621, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5275088008472548, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9714878229045019, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8175567430228892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20394357138454788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9923458163976135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17442866603386498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2506743522852082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.593330620595542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.32997961077254123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9680893274542421, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8386046782383327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24185698576199877, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.013174330389153832, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5395313682078813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5359105998722293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23689780378109515, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49844462390458366, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4107296554803037, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44780117439296463, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03276748776635885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6858781825235394, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2009536775419174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.254041091466771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5271247270275339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6900772386508769, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9739354412405896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11124147894232861, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6684101242585847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44783336851880207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5680268250567848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4782793341280598, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2849762067814381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9951626850922033, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14862475485156823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.797906878310209, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08157770179774393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45141137490512406, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6188781111576431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0781546191546647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03832250785519831, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5300679648510345, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3521896546969583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8776057196410234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.004031653208382169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5785399348293794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4363884551226995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3143823195154203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23214163371509677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44780763555207037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2053388780202665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9725969025496657, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13728789183351275, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7158945454172481, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48484262678760626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.879229318674001, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7344138160108786, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.019387550654765606, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15018752892784204, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.546500884451697, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6025260200262967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9601509714709102, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7192576225280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6830990035349944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03874087588582831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5717068585317262, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30844234819027094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39339008685670684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8129353652488458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38807336788407887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10462501309348582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8157734688322467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06751606815097055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.022262581641212753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32579497790280176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5307053218648439, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9154324276735801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7706130730563667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07793594371069168, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11220803507284649, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3219451265967972, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8238806751058947, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08878591766823907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15376199954260206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6529061699851413, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24941971410422092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2585882388444152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8320396803245687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9176151330533688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5972790813083626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.050596631161516914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.058969230351567425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15733729321909395, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0442922353112043, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8279074105156035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8773969347206663, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5552953177370314, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.222040061336916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17553442577774248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5628176483931571, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8198839403681137, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5427076229446213, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05871338640109025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5100867441534975, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.335423357668742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.867768586316022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2863294087416781, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9720682801673559, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8851204091816338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.899053231837929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5923275148378306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3735131986955249, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23862192852552866, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.17322480157234166, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.06721549111264258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7554602523427387, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27074827464797036, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23087261073021148, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2603107368355735, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2728891084573255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7392556820599949, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7053319734137293, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.028570461547841042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07117634969761633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6634927071506325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6135410596942226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7709925569599763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1323851502371336, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3535755933498954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09788346055864894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27918100146743696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17061737231614482, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13794274878151924, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7194997811222439, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11584341059660308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5297939317703042, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18471666963419708, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20975729215974104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5355247388123914, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08585033451698121, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8296828002835213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.36239051755737894, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8613413873920821, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6851691201171357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18828775063144798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4171689008804229, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6991886994642609, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.840051234264628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06820179833974671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.944143753568687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2834331272874968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6976629965804513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46344496979512906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7809878429688653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8802370433053688, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.46524412010066873, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43378901066076514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9718563496260619, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5614027845562612, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5986435205226053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.22370958746707625, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6858031789985408, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44594969971654796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46547224582118485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9011681644085121, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8439014554442179, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47751398872870654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3731941978541995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8273102724843135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16190691286694303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9054916950957237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07814293037781317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9261007542176187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2553978663166707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44041246094301156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7639963360851569, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4257745430099271, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48269075251044447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6896952602989912, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7385916414525919, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7150593456068024, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5539160644311834, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6717388448948989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.28769436297288986, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4650962774027765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7252479323982988, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7544893621012223, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6305700713889817, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43899093435801184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6518960981453898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7531278914249104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11873400281227675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2790102366873486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.906397493328603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03629214484504506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6060346129178031, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.31381756994001564, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45743844917902843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.260908482240249, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38882114971131077, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.060642307282176455, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7132336562411543, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15617108027357407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2608084169388636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5477026011384303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05037301878774869, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2577399494729773, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6447154474485775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5694744666164777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.008539264805062396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5531372401985806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07936051458425797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11733948424669949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.269592024607461, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8381654295890815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6019554923519121, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11111348420828082, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9969466428607712, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24863868154949031, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9785330457913253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.266259145728829, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1660261071177589, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4059400162048119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5980760240214467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7170329392293169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38518842073774096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6109920125663193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06032124976000941, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5257650048485005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6496505872888667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.705249648991215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8365572849816136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5608823217993948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5059724085940138, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.37475601386939794, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5128516444535587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9521401328049319, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10979283820431762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06047729444719563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4090589060295158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9897295857913375, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8965404917237152, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22816013398495882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9491064878659419, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23246994134401855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6103916555690052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39682862022222487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5922593186385656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8903881965513265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2751379327181678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6692323561076579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18468069496456296, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8220151130232638, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.370037774067566, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2302111697760878, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5105105587888552, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.40542479770953177, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06391763401725736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5552709060543717, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1903885792643487, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8822493942506664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5880103604507732, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4768413181458506, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11623729053076048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4704555666596941, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4460489889453385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21168775350389835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25673443108121297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2478773590237191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8957788007736855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08545450481234762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06536157406063015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.49313771908531456, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6335163895719151, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2900228442320332, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6027461501071893, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5968817689165644, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1307741804437943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9748989432480852, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46689258493853925, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5993985856675548, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42229367093699177, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.031168975655728293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3058180878784771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22670689756977103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8025149439745642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7593819715154242, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6278615726460022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24116278480867326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3729625266314429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24273603374606956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40249162487583146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22882473178174978, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9300578979975513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4706977362417746, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7311636396730201, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7362563185000004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12251207117629348, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8175949040957842, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9230748226207601, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7083158512855317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7347615174773252, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1543629552225665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08835852134664268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7311109745634095, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.359583982110127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.799973469769715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2619291025513808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3134609254814047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5006136656718543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4792672788899952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8501209118652211, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09388370097829712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9783505406931874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.26251453969914973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6229892880968193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.762388447941144, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7626820755725467, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8881613646769178, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9468507115959008, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13418996694087681, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7117512494571128, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02024603776310352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3667784939643277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6581895885310047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9546505880328371, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6607798591242016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6865328059576419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9352567550829136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.934129416479575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2247485223847714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41964960651361416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2295554332747456, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3000740603563776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5793068715520313, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4387285084129473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8043932435274652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0321103664270741, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4020381488392637, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4184184365694297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7761012798117648, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6858049126414931, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10067465529242137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12384360674894568, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22830828344407927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9623450503885842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25970473251434556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42379312941821845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9671648231214625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.050401233424726355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7972794904603449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5785245354888113, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7089806877052933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7839646260160174, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49540469247463825, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8875477799464151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8364453385504749, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3881891816857941, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09401561010313153, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11736049442924834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8544013290181112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1423243205499538, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2939761205686926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5349377120718786, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6783700261625949, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8207385412662902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9024858659371848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46679923990864225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14201855208745418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7059480223988537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6590403100702074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6523656277109149, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7699176558580452, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8235441014491847, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1118867044671259, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40888296672566216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8724923880120683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1501053975297535, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.46748139429437474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7698704381082744, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5710441914924147, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0014824979338403654, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7613425168022501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6278478000815744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1914450005763042, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.648698352028521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2833682249103415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20909082281261093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6572795549998465, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17076430857413816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6788512325244982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.30442610402900594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13210342237092787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.473503616961656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4320843289072964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20181455074044696, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8462091478543687, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8545114582744644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2727036625657724, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.30134873618589153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6644541870141278, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.016110263565833893, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06309233076135112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5439317299803268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19434937110687045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05366414474451364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7540034323315317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7944058326591752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3316395807296133, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03081703092898036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1758690073784932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19087478131700775, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7994590181102668, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5085931195033144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07680616864477718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17640690731192188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22216477787454592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9479131212215752, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.849797368902617, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.369808345658839, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.621488428413508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4952677086430761, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07031400922013753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6731462566482191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4537422757807448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.01715205959375199, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3215377311258787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31236066598150947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5783614217314421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2950349286472751, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4567146610348929, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7693820811514662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7974813209402589, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7676072294661793, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4668995398210838, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8548158783419513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8352541190540326, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45575411126171916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.544893047582951, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39351514766593976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04747556433524158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13489178056294437, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.059239457292749265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21312278738624846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.222791265328669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6452051213909169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5999101717805073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6608407826516123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6818516814631517, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6204262103475875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8038506293090724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4614981729566119, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.266791140098656, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1845549654574301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4350399569268315, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4935429383103733, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.500475545261327, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22565298289160074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8636718221364617, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24336855539306934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4097433905420056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5981361849057765, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6066464983406046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5419637813450788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4432374614720629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7088344703302676, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.747712868479826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2811821864653734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9564059663552622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25907612842924177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44625111680474916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9948089294456259, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09225330008822175, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4857900108109636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6046345205811603, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6139787294948635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3883801990029436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4518495116809631, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19483109416086553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.544774164865766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7485356496080253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20704169909596737, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9523647703336209, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2085279297006979, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12155933551969578, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8103978730836783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6397153502240207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3495317109341851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.940389446956752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9202866312187943, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5003677361980317, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7717882461083083, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10079464074320832, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.04256130703622807, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.817131795897007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.49562688092118523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.34327123376726343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.30249937295474094, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.45334559054133794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22878361506122347, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0706756012177907, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18929336847101386, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.29282653194460395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10066127098724675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47810128142509734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5400624871779658, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7648146550741477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03995369871265941, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.008287167912149895, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35915397483473677, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9531444957315425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33332031679048657, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10902225312799474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.735641917865967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8070139445221489, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5836992349821988, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9077933981432305, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6733499175943012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10099059971182633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8920066053139761, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9239780936313644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6068877685524152, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.17181708678824137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7369057135592814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8094395096258304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33064521515610523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2967908888201203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8074935588323255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1304475149192641, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4633510437433308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.01834234786731459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23871574718231758, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8609473926735085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8174680442312428, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12373822594196149, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5364713371046654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7543379948872904, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5380576182443197, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3424979737299303, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4033486330170166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.010009104118679613, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8418406533640035, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.456937554790219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18480720156466535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40487818795150043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8261485957053594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09091753818971293, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8430688778248434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6367434846534152, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5664472606372537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15950036285121172, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32977354248672763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27105591897686576, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6056858997511141, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4591255542951458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.055320966268300076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20646814444149686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9887253053744587, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3608390348839825, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25786755726695776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8154579447592969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9257189697995949, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9435892591199551, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9981066677153625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24072164948899855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.007081853816942818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9048769434507256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2894704872631755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27616378156578736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2633246443348085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3893407465282446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40950715944148874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5577007915920618, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16953951936394418, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20333333255239294, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9752859373429412, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04666274161390538, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.42436708255189814, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6178166125631528, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7456744403620845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34742034170725633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5832184732354213, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15502015209055897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.889637425097815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2299971930247675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04568382763635004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1979736299662005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9194466658074556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7816822826598384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5427822988637887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.008903771451471476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7076315799926063, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6762259400532242, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2557432615206947, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03883701072192092, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4539889911856472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44721771899751506, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.012025544482105355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6237119269164517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.781832648304293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.01393142115122914, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.356663730876172, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7017264975732993, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9754479731999617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22632668905777176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5941514995663082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9649954917921206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4175668470072458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8006838665821654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7862169896287017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5846785985718606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3536581888291861, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1756422188629827, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7623059933432688, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.04455884573057656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9233531418192906, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.598185752321253, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.966055906948611, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.004848433411207553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9164462783218159, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8882961517275849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07426346956995933, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9492758070469907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4136690719165004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7216467100367778, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.403401566870508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7623472593164458, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31720448644314225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.01383033116938348, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36370273066514014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28718044821652944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3579504451846516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6368746508379648, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8143014744057082, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4075637517406685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9720740150516938, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9008105626972194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05893385122947303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2782099913348881, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5343753795025976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.30851390517398536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2353633004821043, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19988256075995392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.008043355626093707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5457162867220118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8275303691832923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06061253578541104, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8516867894065021, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.44833392289160856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6465807971650104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.002657056338700281, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3021101668787216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4424307425347931, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19189187397112373, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2773886814673967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4532052567985152, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6471077088373298, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4079326997061421, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2888942064837601, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7781286157877705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.589966605192976, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6032974315418755, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.009941716390071909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5274679031377025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6733248308263304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7108589461480752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5633712171566676, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18247539621830433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8218758562089212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2657987250323759, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.01889590030226529, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10717187432184905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20007308631480503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.99895702421931, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5758730513227537, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8584670250543034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06718478896983493, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5828445701559934, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8536966753440982, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16455507020750693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44940704156132405, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.952427642201571, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4030447073355803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6286330073991999, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5002544665698745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.448928981309056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5628939009104736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8937323054473307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7570183178360093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4691452057536829, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2369707095626985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4477654075726516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06411537966246783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7380049510345084, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5186355171394179, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3105458979801683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5758033397634423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5842350579221698, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1388701092977871, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7004659886485511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7011474666370607, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3847007070893578, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8703772641291725, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9081251735603706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32549633243984877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24671181709696577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11728674491312296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4617699004448981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6412090321029129, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6328582099057369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.012237556140771266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45167885106662164, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6762503536821112, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.79265235229887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3347060727095943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8172967925957213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8118166743247455, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.015053338216731493, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6954307393597183, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6798281804044413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.26399408527987833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.31876978723148697, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32848393212107907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5193623722778102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6606424550492431, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20965488310487412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04923526965210945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04205564075758805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24082774326772238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6642192744435966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6084941027288275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7887410709903064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5324879864151555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8213974825905155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254027630222601, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26994415666689875, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2978204999902081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4191289685594868, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20267660114091735, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8724426562806675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5332761542329405, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.27153290082403747, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48018342033542516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5279340220506981, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4996615368431603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1488342128823119, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7531488149875125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49922788826261066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1376482232263765, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.717443467689237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08465570635777797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1361859642671852, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.757270893275297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3076434523973324, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38684414791744737, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08196121533205503, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8553273196239193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18886684678822285, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1425167627986932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0630309720376594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.270471449968233, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22626675459235557, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.69173732345348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6117123587969482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1250586228095465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15629330166009892, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9382962544362627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35812299117197677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17648714146527267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14992932481627874, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2316392154638287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38195442952148984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1629702541916338, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7781158402928017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5362617092242221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5827876741061038, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7582544157780287, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5754873626572465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.21029081744916533, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08466101649203783, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.021623687356375543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3147380461491076, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3092758329457497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.597606964246677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5580037472497479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1462245014063468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808046100868673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7959172622768633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6667022570482464, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38790155653542224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3688063049358037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8090278629635805, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0019993331649286183, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.96201192752784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16489908866562808, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.463060088446168, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19020647875211072, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1650768125385107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5674739613765161, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3716098792631797, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2633994089747851, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.927679971009501, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9530855662618267, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8740251204661362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14108622663745707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18722274305637843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4236939741912995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9103639117031526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2688025832561687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5651819650534826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8207340985824767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7832426294189647, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3516098042751077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4725047928019246, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3721369001818897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.003251891906296267, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.48002133262634983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3974763195627131, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11877616502611454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7070791416610263, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8806048876463946, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5493906442753793, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35764252209509095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4818555626010044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7659014254352756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28081012738364697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6858702019571097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20098739194980508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8803091219882186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24384901458994523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12322583046380187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8880674454361936, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05495408831778015, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6456186331221387, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38552041925910774, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9386534261000303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4219383472788423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09028977977864505, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.018748683895059015, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5113340404500548, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11414734633420665, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8109769700066667, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.29874658725360304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5628541963861231, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10565310815617956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22991306979295212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7295393479557797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3120546069307333, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4586636858947466, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5996023266723085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6682732052092484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7524304500263177, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20659850705874305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.30594989450842514, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7080563360741277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.587829190146071, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8955956561844289, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44394500028821704, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15699613453220196, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38895282461175507, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9729274676121691, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7212239250762549, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8808813763082277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6009181283358722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4245539821838027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.917538853113455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07728005794806903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.007587449008763514, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5199109911170767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3380589960203526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3694754390209116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9344644916740519, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1372946208395891, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.564454652509975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08961095259401564, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08879173288921693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9101809028466588, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.654267994861089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8574978111363043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6203600104145188, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7488238526164954, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08744772162958747, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4822394525169895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5455378778062252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08505697821749614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.019893755953216852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8508814183940989, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5382997693325504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8435062451300395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12445611627909337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9925967603488037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7117742176675643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9097799083859861, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7991943690463499, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.029622749149166294, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8499131744050101, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.178738566705684, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38966938731560874, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3152280194496293, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.580847528580581, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15598637293384265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27652826290453203, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09184553499691894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9026311046793896, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6205879816618407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9310004657206343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.632767263911489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28766401260900243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.787281119819182, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3829808209972341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21948330241620684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35358178157683273, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7916027098027052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09035910708350503, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6008990796919143, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7815949925879058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3061029413753773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6102259923173987, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9203879966159036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5820760689904452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19225919297838723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7199973436316411, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.704145720586159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1429165802846144, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5418393375093618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3604915386953049, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3678901275861779, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4325674714299479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8718244117206277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.799928986662634, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7414025840192844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34715321572773084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0493171685460394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.72033170942268, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03896089421206872, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10127185988139997, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8436793500867892, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9359000104130024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09273754882105889, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.756364346113823, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6851230377692981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9740253793525715, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6556933029244896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14659675454780086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13353058487072622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0762118621090393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10545873398469352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8357765103486603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08103139785933378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1273207556814031, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5802340005969473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8770591529591347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5407539226985385, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8922570057091441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3776335585337207, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6715706325241744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23924407669340564, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9226544031583699, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04586491576947305, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49217515433658376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.37558295575021416, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6830605681401432, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7084772116431532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1799194210312276, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6080385210556081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5229525888177955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1895928448253421, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02817983628146825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8326922446030876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8974251404587026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6949650246222461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4568955583299499, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1372817076601791, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1799805272711057, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4204578270695831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9713956162551418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4971438334745497, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5358745356224268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42258360885604995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7111189114700296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4361849453884299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9011242386747056, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.546884499954418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4745181656294146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5362119140501136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8137357250590826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17160631513629343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3846787729867127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6078127586468001, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3348535956202836, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7608991225222927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.028555191751435727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29007478154660116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5748021260567158, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3838148649197972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2840259553516242, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7093126714728486, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47047978753759456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.878443538745374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9170420779488437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4241853008196006, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9136113515187254, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7138255291887403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7668434268767128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7062900068268319, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5701121798759503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18691953196546285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2889062823713946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10219482975860061, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2660830383716115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20301325596131004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17979941881869177, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4004106710222508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8363022905840478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10801394154079325, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9706523016265609, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0657350606507574, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3008195509315936, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.46162435272336055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5296858772958828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8219245973887674, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9644264875482378, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13473934549674316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8625180645990003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10548538742783875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8603184852014689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06085372942269873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7234060653112941, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4418507661674611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8197665174369253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8909860646471974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15356831169803864, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9874600372590798, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.580088988459061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9469960337071763, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8307661403341695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.28512378824859463, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05888275491284989, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3966779584001434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6827094148672785, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22884224321290692, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43860610888136975, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7617679958285135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3143191416496345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09591919122549863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6322810943398676, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6476657103446963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8384388266155538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4797299413643761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7394468049547203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25487743735917756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5399775861290443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5162371883203285, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6191007162442463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5248141428495401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.31864284465052095, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5168948308097421, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4058817803237318, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1321172542431408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7826513718652317, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13865683292238096, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8180605580413081, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9859965320906436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5417977541782528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3651969103904451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4643710315399432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43236711158005914, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3953468511572571, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45917166584290303, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23485746338007907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16751259227019877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36255298007376613, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5190334104545771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18828318676529876, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.348908882017003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8412253206139919, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44087048739898793, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5449642828099679, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07006245121440102, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8887796361468931, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7293775226458257, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6433884956258631, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8932091198265653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09953215174318464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.00718481087018219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05831882306689984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5119137287512421, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5935618388379034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3926756357757779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5517114909081673, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.705217794572133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9654864709821509, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6245654849546827, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.041252374655261104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20226347546523837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08725918833172597, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3113730774481043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8565030579147945, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4862710074111274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.890143755200187, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5025308233545573, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8610992653846652, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.46286006262008983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12706702614170018, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6588953834558684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38763306876348413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8437756098205549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.583688235597654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3679597317531722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5671867968393205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31929689130596395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12756900765620416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.671198476945787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4054183450896063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20516781020405261, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.28396217297935866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9483355686388908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.27249393627021457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08056405148571333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2911747676271097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10750683571548048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9677924232833881, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5789056585048937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.26133218264831126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5363397525311477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12998093570767932, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6994569266765547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5055611089636649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16645187068866085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18429057112639113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7198477177120199, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7860197264137567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8461571515777446, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6934962862096552, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26925554696910026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17898106029656313, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.21115146174688504, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40689401247567547, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41902582966685364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0727216292794095, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6540273096100757, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.525064710051891, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8561338692990832, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7259206274912435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03771288183731736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9897715861437153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5844416825228609, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36568552628683104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6630822652836665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6667014691025284, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.40417245315506767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7482701315808753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5331794316982823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3680966091118747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9963181952330311, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5393038968140724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.21105720693460706, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17185083547686686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08781726641356702, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3752607286099081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.021087073902561704, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8542844348852354, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9292342125182305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6458280924898094, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.975569560779963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5119204718309138, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03684418291553326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8545550933943897, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16204800115991413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7118330711364318, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9708623883276088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07140984373072867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5826313875212616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09547195221317817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05903580047804091, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8266836185601085, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.024142980702548167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7625432546498554, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7878753631717665, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3286821104089612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25513269186909304, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9901679657271805, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43296421079086467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5047467261472671, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12465585996138451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6971340282865843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9277736835239729, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12641056258353855, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7099445747758006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6729683833633369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9536664942526316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31148779190130726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4698206107077605, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8409691705465012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5294454892579379, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9446849662891723, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5125467082772741, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7960241271776529, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06389738181429605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1417680665656651, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5056160665515144, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.26251063984720213, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6629731575056581, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0855869986938198, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5833345811617388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7615742929541289, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.930772449698487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7718796972235964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07593842496690151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8050267954185024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4363612108504258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2952366320779656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6406435217450255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7941743999753865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15102198483405482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9183035397906112, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5485193428944504, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8331192507599425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9320328028310745, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7014365600000465, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06844652258029593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10011357109442942, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20627254539091733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43122109547207566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11028556904241515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7779361175991848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7272536599011272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7073584544704699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9283298692191786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8485430486112178, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6366072177304098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21200393740311063, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7786931565316491, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5719922737587473, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.029391054546768824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6360591106408917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.727221802604296, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1130352771112777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4937765014194322, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8144370422337162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8147336394783493, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9300830045609081, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08580048097072535, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19364371447818618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6116242555587585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4731347342210035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4730318953508994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28612006531613954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7563067186727934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1491599400528396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13121102657054018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7696837419294025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9111945166622719, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.30297889218302965, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.279955904925157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9638962572677043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3715568920965586, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8222759562331277, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4163872578031118, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6534842198776853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.381085267353513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6078663110547844, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35397145639784267, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9049428339485828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20378947485812993, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8466453611967244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35264351519356807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.00890581355658715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5987598646554506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4760168592793039, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8765441839438843, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14872883104414836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14589335151667737, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2188733081188281, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6592680256994998, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.573270240712483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8264157965533636, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04887476582978367, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08609229491896153, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48556169757002254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3267223216045285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.34987438790563674, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6544779209483851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3320667308473775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.843778251588958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30460012779302326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6187402927883858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34706634351814714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47458317348979695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.017759413019269976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.588431427395635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6918737737499907, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2932358209774648, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07791125656874986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.042827028102237374, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.613425497852391, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.38435748235710854, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.02513800932567345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03904806767524405, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9383452725675205, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8501308289221727, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2990401407278378, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32275557563291546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.782760165071325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6675827273516195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7248049104012613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7372619140907541, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9296059852355871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43503731456297046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3013740808200305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4035103115780927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6155051771716582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.025105847810952042, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24633332919033268, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4401372688061078, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6831506566436689, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7168967331385401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05989436368096479, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8397097397298725, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8299587766124754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6962956415576993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.713313370584364, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8972203367099933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7070987412105045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43786333732638694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47248662738954095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7499883449851925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6105056707494472, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5478635551438975, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7740600043182824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33215925347611597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3190947482828983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.38454535164574377, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40819366506368615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23497662101085193, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35858765768482126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19418216347619222, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.32436584314833095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18004150483633996, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7964902457425911, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5071286149170469, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1896707309344523, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8412051376082508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5279564037645177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3474186903160581, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.758070177192927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24094542384534878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7799583838498607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7100047205503159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2422020988158209, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6169481788784308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.720106095793648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49636874988712343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.037912652254066925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5392037362730124, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5799322114345093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7137086841953648, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.010133829140836825, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7090251865155368, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3079600456786209, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7015714102382042, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13723823075428565, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7187725456364591, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06823582017097385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3574029182204672, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5346979842307231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.009733650372665048, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1762749257410885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5705492581468776, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7180850005972035, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1374498689123531, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8114314618806056, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.783414968662641, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7374282684151294, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4175144112655116, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5680932925159521, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7715977611690028, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5350994025696454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14347867971889783, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18082019875917488, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7219128990609596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.796542559418973, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5646718809359625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16416346282770644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8190071707439806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8686155973873677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08094389221932796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06862545465093528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8417349026282155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7197744885125847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6666214489537767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5071249339831672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2817717768100667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8390275800783491, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14462341327684225, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5887110154946775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8977306333936028, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3737589419733638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8105947469800991, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16708202778249626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9047206741280265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06380284157693006, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9458424020310212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43299653289036133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2027595127760935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5473260545065113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47271176372379076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5316850979050605, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7384515038862132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11866164700034543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10944096041329865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8570000487234972, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9168486005173033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14773849750702306, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26929730904873916, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5028077939629594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.12894286062277382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23536612553453828, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5255725355968939, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23984946454425304, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.49200711988877455, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2276380555026014, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15663394867995017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23251940052541675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6123355575521658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5111463983341271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6417116391274802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8996574954927554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20739376177732094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8159270085647063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2974925266960322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2271098289105533, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6271115519740045, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14407225305201443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17593468969919068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6262609244833655, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48096384215105803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8907210785598847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47093456329584615, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06212300596633025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7038684719216586, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20248943902174377, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5212177638553424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9559036369441734, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07080228935961785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5872744790523912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.40545329126973395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2795121080027305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6993688856276674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2836649906025137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6004621306002613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45089114636178085, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8319251598061683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6040975606012338, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8340219978834706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.02285966468972389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.017724906027475784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9994750667355254, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8182683280576026, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38915687790829345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6589155755780189, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5233459384582546, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4407075637730893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5197900165878366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4772055747850281, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.032491580744463455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6452873539252229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6518371296830323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6987691333445873, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2788068702739199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5414837643918751, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3767246109584892, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04765973870982165, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6167143435688762, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.016102935039475463, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8744343844690265, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10331596943094401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9067242524908059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.45895710892764296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9219987456545842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.876614680254771, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9181977437732558, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.045653596021361986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10087868705806646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8464008908618434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8467294088083057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3916914161576486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9790604923712334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.02082954446446994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3847604122321946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3826017678582099, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5142303262000687, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7150360839193841, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9030103820448379, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7109498292875354, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21698628181893165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.00026670777845372307, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8106515883074235, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27032893910977895, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9523303946842911, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2621123729714827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5427932470169132, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7766248322226612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.45195644391066625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5018602421634266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5798630729779788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9491482442654797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5679936297255881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3103131131853598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8270585463078783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6755739599356785, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8313080598281875, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7961666976218675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.443471271385655, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.695157126682749, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7444400519767396, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9037699746980172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6960711995430939, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.46197676970454227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8173523484543652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8497286259788794, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08198115467267231, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7588136937578986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7714115619784123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.513403620820212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23082716237599943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25045917200723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4725500183943654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19569423197540603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8411228605546741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34840093188755694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8627242199192497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9784428050267375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7608443868374704, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03592177894043225, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7014598607414351, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5145611340679315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6111477057855184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5375211116716223, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7624408737387967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6383140822811717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5644808945727864, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45399320097312756, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17864139775486376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6635454635907689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7659124675781641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9435886846262969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11122196296149944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6805491831072756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8360634766105053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8728289660746369, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8966264069959398, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9623986796415629, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5947688323013944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.29879401170422404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.809787815130451, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.37018602535171685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9648047369175874, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9877572936589689, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5327001197900596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5782920713406912, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3987612683559385, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31072169424676677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9619556280041144, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3739639110957582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8927465744959011, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8909983556295618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5483603367746737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5557020606907024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9562336702088596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47608793092288804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24808781140810776, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8173050628773046, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9386601855953411, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7954464956500673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4301919842165043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8316174943820804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03052618153777309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.39205757085841, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27112656228988596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.348681773211895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.267713774161934, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6948521275030257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4158955984930033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5888973805782929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44483439591178686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8563342787992341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48827668256075785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9467295325243441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24454982530461833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6452681838998733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08576186095447746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7849179636135561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4307008566535777, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7556400012317388, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5165041573957401, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.773660900701951, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9753797414307821, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39492432359120033, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10154111925862397, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.023800486708467794, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.863158238502886, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09396615353311222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8729143593176281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4290398326591187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7915334326169006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6954251240476741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.048487882830199114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9602717256581854, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6753457509492347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6534336964441556, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2410200057686671, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3430200962201502, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.25573952384209586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6491899256781886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7549566209786254, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1180384249489288, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5824783917759639, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7489294855864603, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.052126903508087796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.03992293133795943, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.26216724095650723, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9163736971742389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6997005329815795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11555827330533885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7339752371862083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5936385468295562, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12004059386418486, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07559321579626155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7413902961517551, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6759233819988264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9487085959974666, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9714807788554933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12250361239750229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08632264347043739, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5726340998758088, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5141939696538314, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4996603964411055, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6078877694531113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21630337172491276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.042045723302927884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05468388363232779, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5096499951802818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.011639701240195421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6984428519549781, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0008043787153542148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2958567173100777, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1209027428858982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02952267466306213, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7099703285860148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6538471735764906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8842008466934266, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9237743129464158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5894149851902613, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10335668374918328, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.31536406881078793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.46804102315451446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6583671543953558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3132808675931682, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8709469285351026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9628062509664059, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1168238155900565, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9564152510897723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11757533958139521, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8870396606749507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24844360754296857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15999658911962134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5609318300732569, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6979378373024927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24802045618542734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26995412414289377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06590648932965593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06068819050114005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6451983630895535, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9644557145224366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5052293215466912, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11022008776565206, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8741968707314487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45793591166673897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4131230647466453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10610710686077085, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4960831804791712, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1912589253119037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8578895533941564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6063412688964662, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3565605891442414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12590209489192583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7178817700601867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44066700237296774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2750445084580344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4302977276373905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6507339018835492, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26101918286689196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5697460096887095, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8238885288275299, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.01969573373273037, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8622751555642012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7411347239449204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7704872348298697, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17677771984234747, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6719804542618029, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6195789943182566, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39167627323883947, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1973270579974411, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6063106002890783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4828426576897322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23946267512669084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9910496430778761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8778126878885288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23443655380721373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8132230968968108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9302109653409736, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9332352535790509, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16159656047520188, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7535360387727705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9868628662764241, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.36551052629897685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.02481620972517029, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.352309558625594, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.154987691311387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11736435080576446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3483997795025493, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3485479188058547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19639610524433015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0364718444165788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13939599280849002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37772118463645565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44362098905110514, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5514644367477282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5113811375412238, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.386086799616463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5184154993592403, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.895615316352854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9255458512102059, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7723733963945656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1880380044619332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19978654585553968, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9882500637322185, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5324402438348164, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11661579966133195, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7746694058835255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11073138711898078, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.008454656045128406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3731223335114564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6759113219208572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8678220892415756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9363082269512579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6638285066797336, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7101903614872231, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9228436677222747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2592300418798137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42822079282502035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6252258534015391, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5650064129368004, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24617973041126184, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.493524290016089, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1824738268096313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5442202317186879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6326035783681316, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5726530520823736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5523966517357783, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4433140061820182, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8399442135353039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09224778698889868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.498186355448869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6862557942578824, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21887317802271777, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8307452509762994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4735176061695472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8684710984567721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3295667844912138, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6796040178653111, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5161745335558889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5687740625665978, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6392589600631664, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39834366270287824, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4250334751631546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8317643162096202, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7945951855402089, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.956652779573425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7688991342778133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4048747415376721, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3499871367121512, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2611915132100444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6297833434521893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.42754295506579565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5927665678762242, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9496625711818596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4493351602930904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31806460611966925, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20626998289149157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7424457685733246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7067797567100138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1992843872479091, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47839827213502617, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8241180609501682, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7316603261956913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.39464454024649953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8103361531349764, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11464078398573552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31611744274349807, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2276668399850197, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3851513305463137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7467636132045499, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3105400227049566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016272722071105417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.134998122463583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5411211149719442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20834462304495083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6935241061997215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9907264669034748, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3037162417114947, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8830161055540022, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8651231021018073, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9923069783982337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23150631479856587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20888353994117081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2755467102143352, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6254624852306951, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4343869492100436, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7815569048323641, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8958289761058509, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6023575071313738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06644261116735795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5199608953580563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29834838966089183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1620878149605618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.597395973871574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16976492177276792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22121732538044125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.820678439841029, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9828642599445119, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23570915677266768, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5935474634159015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3188831474461573, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3257970663592862, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.69304421155136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5071790075844345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5650748765878499, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8445184297234312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33066339928755384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9497685070057991, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4901229118383177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24456463005909623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8785623902140964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6585319664849196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2952505205213469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8737077658788044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15529695229252027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3309094801755468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19062709720401494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7985427802255751, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8157720024037347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5471253890774657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8791540516833269, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35087418822452965, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4537639112493872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45080306503980294, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8054733318011482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7391881668787545, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.30291108402349476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.978803696109984, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9714056934432775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9342111269611215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9293851680686591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41541809783055283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8684776140843733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7142629171695705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8914270807930775, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5127224945664313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7278350278257335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7335563358947059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5670118296719784, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.674476792090176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31347591058108404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1846303468913295, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5457671099464381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3394086518704835, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.006414183157521958, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17986468569785918, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8469411428549549, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04836347007121744, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34718824832602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5128780552555574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5804566146819123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8437499880261008, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30325193350830637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8690009962813174, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04874513694609783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9396665394499175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7760851352008193, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.472604688203075, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11877768127790622, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49908804363535686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9183475105677292, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5607195567178827, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09017202815600656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7191641610848372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8144763875572818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21446779980701725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2860314272395874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.42944609189915806, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7504312775575714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7117418583005155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46025109726333424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3701184729117317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42121769072281623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5044206216481697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20949872470739317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7430589135166477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3223141663907996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2089815517984548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6978336938033272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.715780676087026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.41748331422729823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6258551115396014, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8582169698987798, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8084205439108625, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7307862652979293, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7920411673636589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2840864204150795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41344684417082167, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27684591482790655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9884919308888869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9243449610502306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6591859640785094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4342343958764252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40810739818665276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09345646880133884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9622596159612109, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2818908103524471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.053099750792603206, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.369389340207223, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33792411458331806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5063571368719231, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.33470847326277187, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6189189127738968, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40928283080901773, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5788774993655035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9378305045032513, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0955672463189059, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7315827596952846, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3613155890334101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8987625099039278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24525788124391235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2594937851183412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8222716303875837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6395159658225087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021092625796611975, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5006781122164172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48758811355219867, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1729430292311287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.388830612228801, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6937440434703155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8821415054355684, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5063161218237235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.31453795107508364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5508952674398575, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7463917413693257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6302351769103589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5584598181838945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5365655873012285, enabled: true}
species:
  - id: 0
    best_fitness: 8.707510364753707
    last_improved: 71
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9918, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9995, 9996, 9997, 9998]
    representative:
      id: 9846
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9096867953960854, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.14991621357244167, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5982827248916003, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4902908013380607, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7424667381621104, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.24199490996457618, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8209342219908304, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.07970639421861248, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3510926998184001, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.44421747809806056, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.13808941332546265, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.034962007575061405, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6305019143128945, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.07783715378088263, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5404872675608012, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.15438030284533721, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5699991706467005, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.642634686676709, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6837031368349789, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.10072846839164917, enabled: true}
  - id: 1
    best_fitness: 4.5850131135651635
    last_improved: 10
    created: 0
    members: [9916, 9917, 9919, 9994, 9999]
    representative:
      id: 9892
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.836166057279931, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5479363340709005, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.20390853300543732, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.18639712388120455, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6838588916048216, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7538352659488419, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7880143802389201, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6213925135393918, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.03594468376954696, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.1642485049454745, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.02863737753887796, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.31177654791536535, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9895267439632027, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.899345022789017, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7828046958757375, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.49316513505660176, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5756519521661843, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.029312818301265864, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7835563126887939, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6205672924357846, enabled: true}
  - id: 74
    best_fitness: 5.2531599163006935e-77
    last_improved: 97
    created: 96
    members: [9932, 9983]
    representative:
      id: 9897
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6035907252610493, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8575967360050174, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.17820236567415115, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6863895542165792, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.754296614703073, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.12165933286309882, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7829993159347637, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.32077357866519596, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.15186613121735304, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.15224428435689452, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9749710261662556, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.010189663546195327, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.40558253901747054, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9304688497135107, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8471695588845667, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.17421547599912968, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.41456797398252365, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6803878149093587, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7823670689361482, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.1665625691011503, enabled: true}
champion:
  fitness: 8.707510364753707
  generation: 71
  genome:
    id: 7108
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42964557569682804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09703584992916348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5707737196613871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4732908028191698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.01779172967620446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8821775436888175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21009246869848064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3657642458662478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42872913478943353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.649409425841097, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21031286533407534, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8847830874470681, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.673672647746205, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.019731781089500577, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5899096225054308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6429757505692275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2719149770663194, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36536871938184357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7260206100931872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.234432537081682, enabled: true}
history:
  - [0, 0.05378098302763967, 0.0007863593947814405, 0.0055573650489358015, 0, 51, 3, 6, 20, 0]
  - [1, 0.0033768203620571507, 3.586436654313475e-05, 0.0003360599715185551, 0, 197, 4, 6, 20, 0]
  - [2, 2.1888812879258683, 0.04522947907851442, 0.25211291037546235, 0, 250, 5, 6, 20, 0]
  - [3, 6.015666347820779, 0.10871210467960075, 0.7316701479855138, 0, 398, 3, 6, 20, 0]
  - [4, 1.1466356701120086, 0.011554285316511625, 0.11408246314853207, 0, 401, 4, 6, 20, 0]
  - [5, 4.457469747777178, 0.05705323383788592, 0.456687174403193, 0, 586, 3, 6, 20, 0]
  - [6, 2.4332776570535444, 0.05440442429980439, 0.3060379473795399, 0, 611, 3, 6, 20, 0]
  - [7, 2.0000173221761846, 0.020079680971468773, 0.1989917140511015, 0, 751, 5, 6, 20, 0]
  - [8, 0.5820024315591936, 0.0059664056314694255, 0.05790093743289539, 0, 855, 4, 6, 20, 0]
  - [9, 0.013701681838522956, 0.00030204671943638827, 0.0017438037264015812, 0, 939, 5, 6, 20, 0]
  - [10, 4.5850131135651635, 0.04587498039001881, 0.45620057881664094, 0, 1013, 4, 6, 20, 0]
  - [11, 0.12098257106356328, 0.0013917274233392362, 0.012082721625256192, 0, 1111, 4, 6, 20, 0]
  - [12, 3.7344462321925107, 0.039566487977639356, 0.3717164160225913, 0, 1255, 5, 6, 20, 0]
  - [13, 0.5255219414697188, 0.005340983072884165, 0.052282457079435456, 0, 1322, 5, 6, 20, 0]
  - [14, 0.15796248880149907, 0.001609084762814029, 0.01571508931924521, 0, 1400, 4, 6, 20, 0]
  - [15, 1.98624654419647, 0.02151923934303581, 0.19813665431087357, 0, 1517, 4, 6, 20, 0]
  - [16, 0.0005322315767846044, 1.122351530286186e-05, 6.28787703170662e-05, 0, 1649, 3, 6, 20, 0]
  - [17, 0.6657674653553556, 0.007428949854710121, 0.0665285776412393, 0, 1729, 3, 6, 20, 0]
  - [18, 0.32943643133133327, 0.003574312782071376, 0.03278508002303676, 0, 1898, 4, 6, 20, 0]
  - [19, 0.7506395046283802, 0.007552732464597486, 0.07468408652895393, 0, 1900, 5, 6, 20, 0]
  - [20, 1.840321181423005, 0.03087427883063255, 0.2040943581359736, 0, 2020, 4, 6, 20, 0]
  - [21, 0.4697329121906151, 0.008317669404800623, 0.05722177844183403, 0, 2186, 3, 6, 20, 0]
  - [22, 0.20075704356148033, 0.00427438794655095, 0.02705149640932079, 0, 2259, 3, 6, 20, 0]
  - [23, 0.5434197621139265, 0.005548787149105233, 0.05406686285865807, 0, 2301, 5, 6, 20, 0]
  - [24, 0.02432155722762791, 0.0003114741653659165, 0.002454737954213387, 0, 2422, 3, 6, 20, 0]
  - [25, 0.11793731359769473, 0.0021580048692839966, 0.014336552648051107, 0, 2507, 4, 6, 20, 0]
  - [26, 0.009768052136056252, 0.0001966540712040344, 0.0013145386409203826, 0, 2695, 4, 6, 20, 0]
  - [27, 2.976726502383042, 0.03267977154098895, 0.2968911012940596, 0, 2779, 2, 6, 20, 0]
  - [28, 0.25307930948980484, 0.0025318330920258464, 0.02518096954190561, 0, 2802, 4, 6, 20, 0]
  - [29, 0.0006732107976560164, 1.1017457233371551e-05, 7.86871032568819e-05, 0, 2921, 4, 6, 20, 0]
  - [30, 2.5763546708142964, 0.026355111700060486, 0.25634165781142176, 0, 3015, 5, 6, 20, 0]
  - [31, 0.616307464271424, 0.006422620180001536, 0.06132461106653182, 0, 3110, 5, 6, 20, 0]
  - [32, 0.012509829615553955, 0.00016048840861741863, 0.0012673225439831558, 0, 3276, 4, 6, 20, 0]
  - [33, 0.15146725913640952, 0.0018373227707674687, 0.015349078069651481, 0, 3320, 5, 6, 20, 0]
  - [34, 3.6666337960548043, 0.07454291265281561, 0.44035990054772717, 0, 3447, 5, 6, 20, 0]
  - [35, 1.2833216777256289, 0.014511988291112308, 0.1284128969250738, 0, 3577, 5, 6, 20, 0]
  - [36, 8.248208670698318, 0.10562286520866783, 0.8342585654382801, 0, 3658, 5, 6, 20, 0]
  - [37, 0.0579915708445069, 0.0007788379116958929, 0.005890002716227551, 0, 3750, 5, 6, 20, 0]
  - [38, 0.29604008479087407, 0.0033785833967555296, 0.029557835297818035, 0, 3837, 2, 6, 20, 0]
  - [39, 0.3156177595187825, 0.003324071115612973, 0.03140544692192772, 0, 3971, 4, 6, 20, 0]
  - [40, 6.238553585396507, 0.0626953684381877, 0.6207040733866473, 0, 4019, 2, 6, 20, 0]
  - [41, 3.2956695962112703, 0.03849912765862282, 0.3285701662816088, 0, 4194, 3, 6, 20, 0]
  - [42, 4.885130602728319, 0.0518988258409516, 0.4863731829129022, 0, 4206, 4, 6, 20, 0]
  - [43, 0.5023833390043457, 0.007439350275611501, 0.054534904749703135, 0, 4340, 4, 6, 20, 0]
  - [44, 2.0604073074405225, 0.025262840867226508, 0.20949177931557364, 0, 4444, 3, 6, 20, 0]
  - [45, 1.631564433112488, 0.017217027915083373, 0.16237304850739412, 0, 4575, 3, 6, 20, 0]
  - [46, 0.05554650874163303, 0.0006020833709071568, 0.00553150528519873, 0, 4601, 5, 6, 20, 0]
  - [47, 0.07258954269434682, 0.0007523248132217418, 0.007221421856942418, 0, 4739, 6, 6, 20, 0]
  - [48, 0.14646949876497617, 0.0016225097555310466, 0.014596766345069291, 0, 4874, 7, 6, 20, 0]
  - [49, 0.3154927167546262, 0.004247056053622884, 0.033097458900120516, 0, 4944, 4, 6, 20, 0]
  - [50, 0.44920314568052566, 0.004793826542303388, 0.04476141853555679, 0, 5044, 4, 6, 20, 0]
  - [51, 0.0036824211031763754, 4.3505489216803547e-05, 0.0003706830564353871, 0, 5138, 5, 6, 20, 0]
  - [52, 1.108617447497339, 0.011199650648746553, 0.11030038904769172, 0, 5295, 4, 6, 20, 0]
  - [53, 0.7385822975303461, 0.010900912867203238, 0.07701426694063769, 0, 5326, 3, 6, 20, 0]
  - [54, 0.0037621255073640144, 5.658516739204916e-05, 0.0004024537189816933, 0, 5467, 3, 6, 20, 0]
  - [55, 6.151947325446111, 0.06656120337744154, 0.612572178983209, 0, 5552, 4, 6, 20, 0]
  - [56, 1.1423206580852723, 0.01878749424750904, 0.12941630647895128, 0, 5658, 4, 6, 20, 0]
  - [57, 0.6976781290935729, 0.011869766476807111, 0.07618998269798744, 0, 5765, 4, 6, 20, 0]
  - [58, 0.2977544320256139, 0.005835680654947589, 0.039882930956007985, 0, 5841, 2, 6, 20, 0]
  - [59, 0.18308164643214234, 0.0022253961758713424, 0.018539391487096882, 0, 5928, 4, 6, 20, 0]
  - [60, 5.720454304976205, 0.06162903927342729, 0.5703190657615409, 0, 6096, 5, 6, 20, 0]
  - [61, 6.702660028299521, 0.10361216684424139, 0.7163718557818062, 0, 6132, 4, 6, 20, 0]
  - [62, 4.497666329042671, 0.07192419492631888, 0.5085085962033209, 0, 6238, 3, 6, 20, 0]
  - [63, 0.0021099555957281367, 2.3919792377765486e-05, 0.0002105319482738451, 0, 6391, 4, 6, 20, 0]
  - [64, 0.0030333751362957686, 3.123002216781625e-05, 0.00030176531486731187, 0, 6401, 4, 6, 20, 0]
  - [65, 0.22463014142563592, 0.0023054339500935997, 0.022350675614248198, 0, 6586, 4, 6, 20, 0]
  - [66, 0.010496802507124502, 0.00011361399704458171, 0.0010449144620485794, 0, 6683, 4, 6, 20, 0]
  - [67, 0.01504851727318372, 0.00015774872276152398, 0.0014979899134924337, 0, 6701, 5, 6, 20, 0]
  - [68, 0.020210319673571633, 0.0002907329454260029, 0.0021629544816811814, 0, 6815, 3, 6, 20, 0]
  - [69, 0.00023206677147115054, 4.9708115832758465e-06, 2.823467457909999e-05, 0, 6945, 5, 6, 20, 0]
  - [70, 0.9693310434565323, 0.00970033051164341, 0.09644654039065097, 0, 7092, 4, 6, 20, 0]
  - [71, 8.707510364753707, 0.08910373691744437, 0.8662803591674019, 0, 7108, 6, 6, 20, 0]
  - [72, 2.002624972536748, 0.0348992581120885, 0.21921869305858252, 0, 7291, 4, 6, 20, 0]
  - [73, 6.063764571305739, 0.06068171743612309, 0.6033325858191566, 0, 7382, 5, 6, 20, 0]
  - [74, 0.0007599593018249747, 1.9659382150938504e-05, 0.00010852522782960469, 0, 7426, 4, 6, 20, 0]
  - [75, 0.18308164643214234, 0.0018446258841532178, 0.018215265149361747, 0, 7584, 4, 6, 20, 0]
  - [76, 3.971536302918158, 0.043445145550678355, 0.3953624350908302, 0, 7679, 4, 6, 20, 0]
  - [77, 0.3299810173595666, 0.00579944634477395, 0.039167792243723215, 0, 7745, 3, 6, 20, 0]
  - [78, 2.9028597442787296, 0.04055433208091068, 0.30739397022826953, 0, 7820, 5, 6, 20, 0]
  - [79, 0.4697345950207611, 0.005046611600739913, 0.04676815739969179, 0, 7983, 5, 6, 20, 0]
  - [80, 2.200707171338618, 0.022552260949181693, 0.21894112578965724, 0, 8025, 5, 6, 20, 0]
  - [81, 0.002912389051588279, 6.39615799326251e-05, 0.00034903162154552704, 0, 8109, 4, 6, 20, 0]
  - [82, 2.243123347893515, 0.034327067683862754, 0.2492393120208887, 0, 8268, 5, 6, 20, 0]
  - [83, 0.04839502190705325, 0.000500529152831219, 0.004815200606892635, 0, 8362, 4, 6, 20, 0]
  - [84, 6.009939097340815, 0.061012007529096926, 0.5979085336226676, 0, 8450, 5, 6, 20, 0]
  - [85, 0.2732358666698711, 0.003960078398377448, 0.029618911734424838, 0, 8555, 3, 6, 20, 0]
  - [86, 2.732471700403809, 0.048763907707851856, 0.3240926350480497, 0, 8690, 5, 6, 20, 0]
  - [87, 1.930359443330537, 0.020595841771565492, 0.19211323403719, 0, 8795, 5, 6, 20, 0]
  - [88, 0.7869043724702091, 0.01839622449914022, 0.09632945392956442, 0, 8826, 5, 6, 20, 0]
  - [89, 1.832161897654575, 0.023809698824866502, 0.18522653261821662, 0, 8960, 3, 6, 20, 0]
  - [90, 1.485351496852886, 0.014864921379018054, 0.14778949502848246, 0, 9029, 5, 6, 20, 0]
  - [91, 0.018532383815460768, 0.0003136341683961125, 0.0020697390607159775, 0, 9130, 5, 6, 20, 0]
  - [92, 0.09743116626662827, 0.0010044774477703966, 0.009695864657614604, 0, 9238, 6, 6, 20, 0]
  - [93, 0.004563943117339378, 0.00010116879167598599, 0.0005345355331708578, 0, 9360, 5, 6, 20, 0]
  - [94, 0.139694741616675, 0.0017898903254626253, 0.014212492661989037, 0, 9440, 3, 6, 20, 0]
  - [95, 0.08357884680750964, 0.0008739835443261346, 0.008315754149043451, 0, 9508, 3, 6, 20, 0]
  - [96, 0.024709759407082938, 0.0004680673453492082, 0.0027421095285437465, 0, 9605, 3, 6, 20, 0]
  - [97, 0.32062153750293315, 0.006199532783179115, 0.039271356225404605, 0, 9789, 5, 6, 20, 0]
  - [98, 0.0014086939277597685, 2.5417025807305302e-05, 0.0001525787224837558, 0, 9862, 5, 6, 20, 0]
# checksum fnv1a64 5bcf0beabd2a85f7
