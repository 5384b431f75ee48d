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

rng: 5795480874575758406 4360598874113198013 67445207953600421 3404634652994677125 7819914374820641322 12952378581012439162 3534899729464900854 9688254876051424412 15074267460746511718 7076042968784588410 18206619135673127476 4102044177010796843 1938370795954554669 7778202021738956197 13176103438980139101 14607799463106168682 4005001796033600164 5835250988920201044 6328572093930376595 4439641519390983911 7322586211658984628 17997871482769817782 5089836357421620073 11183660590510109593 11664109404145819384 11465572054117646316 16296314705474587720 7968731833119514257 3738560260864615206 16708059862939467931 2622694107934309341 6327225148568289630 8311089628931916234 14285542437937574233 7613083853830238400 9927906220288854043 11066219887546068900 5572476304405725495 16281034807146959790 72497974745753657 2699173983813034237 13860210408344862422 6909052580230559367 43585312639666917 16286074309235895436 13722389610750680839 12451069195676256098 17220680405101290894 11118513479159336451 12512191250325745209 2715489496870796694 4756769296505177216 6958532102076795691 17188848905638995042 16337042729384939067 14932690973107698451 3555103421114009682 16877987274143837100 13759364170338269971 2608313469408932199 6429764916060808844 8488211463554549912 10051465914919855063 6251812164385806407 6999757399104632658 5620158231016841371 11554370439220052234 1321886045803818717 6621409318968981186 3603296226645907505 13133018162078287655 1899408932271434846 2630114075375257916 10364491183680056990 3768305865589830331 11775141992274231566 3987922380383174049 8095749609911902768 1684253002137811543 7729053600849493633 6346216984573621128 12929036825550194123 2847611900505335632 2126650168641220063 5762706539924395307 11227436754466584175 10204553983864401074 4555555878937685885 15692955919704278937 6173255766199758460 17386532464996268153 7052630511307519705 92472259583610703 4186962217913813335 17835807952090519479 3761263109875250224 10617494696387089285 3125711249295844530 10735185425163692766 5622120744038046001 13101004783159183205 8912425039175647359 11355553433880378382 540907423928535654 963335309421794359 12437586020164090964 6657912727849835297 779303913621644857 14397894460504069256 8880505005434043058 12467907044619432003 5613965746554251941 5262013451197025660 17598562203421707430 13222425703385110581 7860210750601770757 6418116626172167220 10353903877911540421 16505320799593504671 9795021150094498543 3246973685803686413 2489191958082696059 8054764628006219001 4178099796144513962 974253757892141114 12612666486045835380 2564616471819461389 12699769722493444562 7991213010993574842 16935562400679886231 8213004968126544099 15083039479872945925 620662746534953641 13826444144136639027 12779055143753958745 2006204285922417193 472927990370955944 10376332814358588890 1388086071043809715 4135532660282185734 3226424464348679024 17566510544114985498 915667708953202458 17709235065977588365 13590950607395185979 17692452962581955355 3109739586990699929 4010909379434147241 13963308217909821514 14244629939887888683 9471036255348758876 3298009853349138603 14881962588123205136 2139448782729097422 11445010888941853153 17312789463774555987 2091234473281808816 6035653776014136876 12025242270647262472 12331287334515028208 15718074806832796428 2411737319372135895 2371054350459864922 3486287825523851312 4439224094310999441 14188731110591860643 15012842208266605521 3591007089352520560 16340987443764539988 8895055375353069988 16663271554674002316 2422331749573190850 16077717245335906408 9305515528481614911 8985486347648858050 12362843992929305790 2368873408395693747 4101815458883283282 16519712011381226796 6577459582929529126 5151542201412381535 17523024141176977798 14982844622109982326 14144029631370481299 9679332749983057758 10395504135452250001 1454798206479574474 11460666048845299815 17879923095494963686 7561236958627072956 1891400816808856570 14527402422177569032 8832855605775020703 5281930802424557372 12557513568935657551 17669535377402214145 3264152751158676483 6367908851312067743 1637529990323327957 4845659685780556467 249823546618446437 7849529263150009290 15870910150585724946 38227090901077155 5972355658211686654 10260666398497054251 5005796889782773593 12459565999408599031 18180652072166118821 6652997627189977525 5640762116916472798 17677071581118230712 4307262152390924230 14481114819436364160 3270294590777524426 2849385411383414748 5091492897602890715 12590865830716613692 13665003680081680140 5144105598970246209 13490561419254871232 3131045205513338283 7723077510480378990 8000052864857129126 18085988600131221544 12308628356196714792 4769312028703027517 5256588348879347327 4668739687388530770 5061587405593203818 14785178202560688138 5410386955138178509 5169640822970279994 5966126832803536427 12370446090191560610 11539531288026830252 13327540848802920485 17965730051703123148 13275202844372113130 11859870048921698455 9858929032481084620 4293022407377702137 2391004184831730019 11879226838633027666 8897892456076231248 4728057753152355813 12106402862809324332 14665668534772427775 367958340228279074 3406454827448439328 17673263410597484704 14367279712578931468 3930114108520995691 14249305781910617775 3144649592534173963 3917938314112677225 16645292257366959226 16117090049153969932 6740200650252469612 2029509587038561397 17851739691128381513 3264005024433476337 16485952332458321365 7216430575503477868 18416143593325178981 2922398635219567153 3829657485133141819 7368159462294151200 12839661966612208698 13356396548698878768 1178180023237374000 18402938806897441429 8665138882663839857 2379754967577607697 2884685501437624008 2532195610744246971 11054855440109660138 6485768701355873995 15581729820842409909 3464898221441912173 5999932020160164884 13153043666520882591 13450108152147797176 636925578232619602 13082352697340422672 6080869454200215344 238934295519203007 669334972359056011 545607237438402246 7053519304550387607 5712079730838221125 18398619391557904690 14290365220010963196 7326305944576774753 9855171114793802028 8660754248923495053 3725966910945567340 9939504741501012657 357916942780756502 12261858435052654126 2740582783963282180 16800563715442231885 9295130170922082035 17256530461755190204 9403641598976739973 8583859321513111888 18099855043668490198 1906014123084859422 11374629003125338064 15083731186230143349 11236982106407456563 14260960808539008368 200
next_genome_id: 10000
next_species_id: 204
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 5, 21], [10, 5, 23], [11, 8, 25]]
  splits: [[0, 8, 11], [1, 5, 10], [2, 5, 9]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.344772709523343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21413194595683416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8020358568042845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4769795899997364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3741316557548469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.519361898400432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2791811776403756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2518554753185616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2079035839573358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5089744217037542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8795306460623455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07034107369940368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6127210248290743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21799633460915843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.628642848548557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10331499563559948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48623648093865335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4794996821703779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5263101234874241, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.557191744466665, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9627675960858464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0784725223586815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.611640365733189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2751476165535254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5792543854738503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.519361898400432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.022527224326719, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7760189378288029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.339379587487022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32722536020312176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5363189362398222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8831225440540194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32736926620557566, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8573182201737154, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0099749202500026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19862210850214193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3908255573084354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7082997467394123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5472218993632252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0614735773561297, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.344772709523343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6691337844368213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4295091660003543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2751476165535254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8590194197051035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9723279961476283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5038056636100858, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5438224202309438, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8345796863465913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6061267820557967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8795306460623455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7781750342641878, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13062659515643482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3558398826528073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.196960751918719, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19862210850214193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48623648093865335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1782113818242982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.41730458556431316, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0614735773561297, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.36557014320298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8009330615559349, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.26857292318424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5026780133995763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.922119053124354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7448477095054846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6567293285711133, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8348623114874467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2977911609708346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6869937018639525, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.953717034778889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2206731469946153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6141478080421191, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3558398826528073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8430941441245183, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4050576101235115, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10730261271892894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1372822010881516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6565893285059, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4840147432421946, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4515451975335836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.349305829237421, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2382174973666376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.232097648699797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.546181620094471, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6567293285711133, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2800498039002076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.097395877618143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5428306589792421, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.703083092600041, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9915939648232182, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13062659515643482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5643534400718058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.915102013753026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4050576101235115, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2747654720160262, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8565167886670126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9464842476167452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4840147432421946, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2834740648439404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7818460847897116, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4295091660003543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.710761295268975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9334840569532229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6720736042338198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5038056636100858, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.036948842511201674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9861449669653135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3417484875586876, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1584421271006595, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16420105178121036, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4297199997746852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3558398826528073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8430941441245183, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08265694036513431, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9348059401100022, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1782113818242982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.41730458556431316, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0708710662823813, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.631774654000085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.349305829237421, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4130933150658085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6913739749703796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.546181620094471, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.857265680115557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0501122403384109, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.501005993608864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4615306894137404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45258029718265236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5334633289535702, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13062659515643482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8137520562037143, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5605660387575746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.61043080618906, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2747654720160262, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8565167886670126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8991015713869381, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07552070272484424, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.344772709523343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0784725223586815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.611640365733189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2751476165535254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5792543854738503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.483205162817889, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.022527224326719, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8952289253367736, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.339379587487022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5385809695978284, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2323822018444373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07034107369940368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13062659515643482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7969334749931409, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0099749202500026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19862210850214193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48623648093865335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5633301178072172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5472218993632252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0614735773561297, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9157205473176462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4864599096556055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8020358568042845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5899856485233386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3741316557548469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.519361898400432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2791811776403756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2518554753185616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.771325194598354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5800430595401801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8795306460623455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07034107369940368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6036726689102518, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6457408257620307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8430941441245183, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4050576101235115, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06484949332121492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1372822010881516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.41730458556431316, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.557191744466665, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.344772709523343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0784725223586815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.490659912638447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2751476165535254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5792543854738503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.546181620094471, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.022527224326719, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8952289253367736, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.339379587487022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5385809695978284, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1082765374616528, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9915939648232182, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13062659515643482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5643534400718058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0099749202500026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4050576101235115, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5256117573199434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5633301178072172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5764498952564844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4840147432421946, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.344772709523343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.524094912790444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4295091660003543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5026780133995763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8590194197051035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4992338352005539, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.836855222562554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6137136151316025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9861449669653135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16979785590699953, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8795306460623455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07034107369940368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6127210248290743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4055717664764163, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.628642848548557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10331499563559948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.888995299177977, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4794996821703779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5263101234874241, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0708710662823813, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.31113050699324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6691337844368213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4295091660003543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5026780133995763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5765325895298781, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.229641981697506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3480422876447027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7165880508232882, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7081898197446748, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7953919825706273, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.375741360515706, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9341915613745637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13062659515643482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3558398826528073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8430941441245183, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08265694036513431, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.888995299177977, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1782113818242982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.41730458556431316, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0708710662823813, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.422373097052457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8009330615559349, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.26857292318424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5026780133995763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9211083707993029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.0502502232110915, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6567293285711133, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0501122403384109, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.771325194598354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9362263558476084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8795306460623455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9915939648232182, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23689177975850428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.042680110102891, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8430941441245183, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4050576101235115, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0137799657106803, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1372822010881516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7776978680555292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1897990018688832, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.8845654749494267, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32953521406021563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.767454990845339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5026780133995763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8590194197051035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44645233146456875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5038056636100858, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.648747138871288, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9861449669653135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7953919825706273, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8795306460623455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9341915613745637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13062659515643482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3558398826528073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8430941441245183, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08265694036513431, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.888995299177977, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8208792306955508, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10767245755959898, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0708710662823813, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.344772709523343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9647248057008967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.611640365733189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2751476165535254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5792543854738503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9723279961476283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.022527224326719, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7811498295824595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.339379587487022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5385809695978284, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.47534978420761664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07034107369940368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13062659515643482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.066988364438426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0099749202500026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19862210850214193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48623648093865335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1731164913091625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5472218993632252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0614735773561297, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0542000235382365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.948790567993193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3922383332059391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1978991493441065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1847322397293176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39330528821016064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.702845204594674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38430569792098823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05434576140788999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8544303929372735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9080500301514292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3667566614511018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5017852755086455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8346401989682606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.280600848078874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15650440360947515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.023483018203057426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9291512629734775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06502556074224453, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2168813680755275, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.424375331311177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9404494039486225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8117481839993502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5312756637108413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8775701443081783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39330528821016064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -6.073924797177263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6046233389994119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5543485365359231, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8544303929372735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9080500301514292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3667566614511018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9048673947693449, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6966459104573413, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.619596710603172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7335953942155355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7846190771212667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2211752003488394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4802200449180296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2168813680755275, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.424375331311177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.854231391542137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3922383332059391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5312756637108413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1847322397293176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39330528821016064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -6.073924797177263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6307005976540463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33342736684246793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46983261972395635, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9080500301514292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3667566614511018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9206482451200967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8346401989682606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.619596710603172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46121196195419206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8987964778203803, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9291512629734775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4802200449180296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2168813680755275, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.208481314711507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.948790567993193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5014978206371794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6788945487574494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.011539448179754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39330528821016064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189353869513431, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6307005976540463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6249103637456519, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2795625589933448, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9080500301514292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3667566614511018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7952953228211104, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8346401989682606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.312617694417977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.42000690184906114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.023483018203057426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.272338107425242, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4802200449180296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1028641133704572, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.424375331311177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1153073598724994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2984702289226133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5312756637108413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07852552948182412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39330528821016064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -6.159360842917634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5422992307319716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29598627038863634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8544303929372735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9080500301514292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3667566614511018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6600942005935263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8346401989682606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.619596710603172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2150766557231884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7846190771212667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9291512629734775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4802200449180296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2168813680755275, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0542000235382365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.948790567993193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3922383332059391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8053984188998466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9350118114146504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39330528821016064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.702845204594674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6307005976540463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.042236157101386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8544303929372735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0105667066429667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6573129543097176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6600942005935263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8346401989682606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.280600848078874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15650440360947515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4135239581030376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6277445498868595, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4802200449180296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2168813680755275, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.208481314711507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9934621813835327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4181000632132302, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5312756637108413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1845162300636853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.525259152007186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -6.073924797177263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6307005976540463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3355631558015535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8544303929372735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9080500301514292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3667566614511018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5017852755086455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8346401989682606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.280600848078874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7335953942155355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4223271759262037, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9291512629734775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4802200449180296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3018227104903647, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0542000235382365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.948790567993193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3922383332059391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2651323906498635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1847322397293176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39330528821016064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.898673141538921, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2662443433089481, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05434576140788999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6892860379645684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9080500301514292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4898136801725523, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5017852755086455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8346401989682606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.280600848078874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15650440360947515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.002893031608019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9291512629734775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.332834921079427, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2168813680755275, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.424375331311177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8045738365853325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12981639999696998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.865164687268387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1845162300636853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39330528821016064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.1663194276974576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6307005976540463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.042236157101386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8544303929372735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9080500301514292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3667566614511018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5017852755086455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8346401989682606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.280600848078874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7335953942155355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7846190771212667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8100964162501276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4802200449180296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1028641133704572, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5665132355795643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9338929847688722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.636834750553619, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4398984943750435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2482799483130376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.01571903217986459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.392673090676541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5053702290277976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39748926918663985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8642582077029146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5060629454081775, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7141411899075407, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2132957496229086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057573043871676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.443083703432218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1662480549472862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.246720254506978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6391325406321409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7686407826163002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8865908456958795, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5665132355795643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9338929847688722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.636834750553619, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4398984943750435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2482799483130376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.022693921122185816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3605893336458554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5053702290277976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39748926918663985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9162380563025567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.7699246615748745, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8928430326165817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.273456127413166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5518928544970818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.443083703432218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1662480549472862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2368579161388538, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33861520256412325, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7686407826163002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8865908456958795, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5665132355795643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9338929847688722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0780643718294334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4398984943750435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7793126104679997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.01571903217986459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2717334816347847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3777440350420332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39748926918663985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9864465314146331, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.702439052473915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7141411899075407, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2132957496229086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5337761842040152, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.443083703432218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1662480549472862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3669578330206753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4946924836268838, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7686407826163002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8230229902701869, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5665132355795643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9338929847688722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0780643718294334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4398984943750435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2482799483130376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8333933623991521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1682057244889474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8408990219744309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.534454244219412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9162380563025567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.702439052473915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8928430326165817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2180093222151172, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5518928544970818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.337969325891001, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1662480549472862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3669578330206753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6391325406321409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2465719158310513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8230229902701869, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5665132355795643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.418791621846557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0780643718294334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5331333258001613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2482799483130376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.024054952585638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.392673090676541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3777440350420332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39748926918663985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6112192380514405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6835884955595843, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1961812475550846, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851149422256425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5518928544970818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.5662833011375925, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1662480549472862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3669578330206753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6391325406321409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4352803762809896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4352028887001045, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.366593341477409, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9338929847688722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0780643718294334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4398984943750435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2482799483130376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16847734590419083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.392673090676541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3777440350420332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39748926918663985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9162380563025567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.702439052473915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8928430326165817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2132957496229086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7620363054652111, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.443083703432218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1662480549472862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3669578330206753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3618657177772464, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7686407826163002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8230229902701869, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3453197538596218, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9338929847688722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.574845925469134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4398984943750435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.345564440819018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.01571903217986459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.410748094352967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5053702290277976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39748926918663985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8642582077029146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.702439052473915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8928430326165817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2132957496229086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5518928544970818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.443083703432218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8891267217342917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5771594391079083, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10943691557920276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7686407826163002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8865908456958795, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.967308734911395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9338929847688722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.7716399074306617, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4398984943750435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2482799483130376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5178296662731598, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.392673090676541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3777440350420332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39748926918663985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8642582077029146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5060629454081775, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8928430326165817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2132957496229086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057573043871676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.464483369329845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1254389531088576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.246720254506978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6391325406321409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7686407826163002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8865908456958795, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5665132355795643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4476771197124108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.7252386238853847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4398984943750435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2482799483130376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11884966934291273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.392673090676541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3777440350420332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6831643307870909, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7172856712083346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.679979247129351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8928430326165817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2132957496229086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2237413903242707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.221584568468054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8105631824138373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3669578330206753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6391325406321409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7686407826163002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8865908456958795, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.6980912104580446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7816370681273388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.636834750553619, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4398984943750435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5846211832611918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.01571903217986459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.392673090676541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3777440350420332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2624734344260028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8642582077029146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.702439052473915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6052831301189228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2132957496229086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3177025508872857, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.443083703432218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1662480549472862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.246720254506978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.316476452729898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7686407826163002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8230229902701869, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.131058552761976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0618024852952557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.959223412802261, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4398984943750435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2482799483130376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1187378507594121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.392673090676541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3777440350420332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4177000254587786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9162380563025567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.702439052473915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8928430326165817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2132957496229086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.934621447313948, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.443083703432218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1662480549472862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3669578330206753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6391325406321409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7686407826163002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8230229902701869, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5665132355795643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6742288927208344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.958702385053733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4398984943750435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2482799483130376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48424758977570326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5887767192262876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5053702290277976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39748926918663985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9162380563025567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5060629454081775, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6737973166658716, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2132957496229086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5518928544970818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.443083703432218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1662480549472862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.651765609617808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6391325406321409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7686407826163002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.066147294538287, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5665132355795643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9338929847688722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.918903276205612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4398984943750435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2482799483130376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1252750983651945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.392673090676541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24404584185326028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39748926918663985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8642582077029146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5060629454081775, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5617900816017912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3784379886729847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7020977122060217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.443083703432218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0989248347891423, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.246720254506978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09000454636622246, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6644388726919266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8865908456958795, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.202851128076332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9292554898400256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5968531870802334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2362578212874291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2482799483130376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5178296662731598, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.392673090676541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3777440350420332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39748926918663985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1015013237708242, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5060629454081775, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8928430326165817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2132957496229086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0140992117497507, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8917339267568052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2736374568586974, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3669578330206753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6391325406321409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6743633024820233, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8230229902701869, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5665132355795643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9338929847688722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.636834750553619, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2864912979774934, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8893264487468784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.01571903217986459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.392673090676541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3777440350420332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39748926918663985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9162380563025567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.702439052473915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8928430326165817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0540037362520651, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1057573043871676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.3426803007749015, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4428050409315556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.246720254506978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6391325406321409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7686407826163002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8230229902701869, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5665132355795643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.522628569998121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.636834750553619, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.317995811070391, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2482799483130376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5178296662731598, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.392673090676541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3777440350420332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7278760108350901, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9162380563025567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5060629454081775, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5453960139453615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2132957496229086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.619290261528346, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.443083703432218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1662480549472862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.246720254506978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10280711984462587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7644602762063624, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.684778868795352, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.396607236362953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4809316037819436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3950314511313016, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0041847920827491, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1449723767987383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9539641901299816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3529329695179833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5894265841769222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6226642870717343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7892148169009874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1306207522147118, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44107702411858035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.006617029650597073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.777534434364592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.248089974192752, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7509042216351685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6065451821315775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.209216609475881, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.211259531206651, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.396607236362953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4809316037819436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3950314511313016, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6355930942659789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1601179863730375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9539641901299816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3529329695179833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15888416955996681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10577463130592402, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.753275576077875, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1306207522147118, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24368037430667716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1831432444176508, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.777534434364592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.609931969832049, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2585690028945002, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6065451821315775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4521469492121644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0080869313957237, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.396607236362953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0804937803765844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.998971426920438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6355930942659789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1601179863730375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8426767357876715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8851489405637176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15888416955996681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10577463130592402, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9598569808839716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.02983262701229572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1151775412686886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.006617029650597073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.777534434364592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.371210718400893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4664742739013348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9716053698802662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.207164623613822, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4242682677343175, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.396607236362953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4809316037819436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0843711426960305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0041847920827491, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6721046039517895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9539641901299816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7929837666184172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0302946798221657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6226642870717343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7892148169009874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2636039675981787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6222201739543911, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.006617029650597073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.777534434364592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.058652242711947, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6630337547674712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3575315353247091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5422535135635265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.211259531206651, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.396607236362953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4809316037819436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0843711426960305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0041847920827491, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1449723767987383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9539641901299816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5277609574668118, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2029578462924377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6226642870717343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5360636149912172, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2636039675981787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9358450442726846, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5059380359787764, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.777534434364592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.058652242711947, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7509042216351685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6065451821315775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8099850803347026, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.211259531206651, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2939349525677195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4809316037819436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5467826094542207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0041847920827491, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1601179863730375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9539641901299816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7947796992119311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0302946798221657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6226642870717343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9598569808839716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2636039675981787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6222201739543911, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20372851578654055, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.332410307481691, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.058652242711947, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7509042216351685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9716053698802662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.207164623613822, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.502328831768053, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.396607236362953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0804937803765844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.043896547462284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6355930942659789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1601179863730375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8426767357876715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8113891324683773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7947796992119311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15888416955996681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6226642870717343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9598569808839716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2636039675981787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6222201739543911, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.006617029650597073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.777534434364592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.371210718400893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7509042216351685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9716053698802662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5422535135635265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.483137420011667, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.396607236362953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0370614545803907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.097235920728948, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9118896287298437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1601179863730375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.400644502547235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7947796992119311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48916140747487113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10577463130592402, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.024063443211956748, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28143749830962367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44107702411858035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.014413137748013012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.0746668575596985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.371210718400893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4664742739013348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9716053698802662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0418467284901256, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.209920801230447, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.396607236362953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4809316037819436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.043896547462284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5821562795538877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1601179863730375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9979170972892426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3529329695179833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5894265841769222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6226642870717343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42448530270171525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8487594598957064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44107702411858035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.006617029650597073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.777534434364592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.371210718400893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6720721589429215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23868027674485848, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.209216609475881, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.211259531206651, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.926284025286623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5895432601293333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2470286561207547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.022160024662041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4291767754341397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09584983526346241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22635442322667243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7783514680192123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2922271045966809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15985378275784692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29116452663585235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3868959198304331e-05, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5714166654446315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47241073341526707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21503315932456535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9194099588848014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.296649594915867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8555762922461064, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.691120133656779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5895432601293333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2470286561207547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.022160024662041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2052574484654803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09584983526346241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22635442322667243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7783514680192123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5178758744727985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15985378275784692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29116452663585235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04388963658478573, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5714166654446315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47241073341526707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21503315932456535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9194099588848014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.296649594915867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8555762922461064, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.926284025286623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0028454005488541823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.146210867483151, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07644639541515197, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.022160024662041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4291767754341397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26657121879373324, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.128997013207957, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7533353434125573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.764934765577429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7176398535837857, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3404323883305878, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3868959198304331e-05, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8020970192443402, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14293174545779896, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21503315932456535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.707559791322441, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9687745473306975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8940754109526146, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.926284025286623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.053346246350586254, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.482859499231275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2470286561207547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.022160024662041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4291767754341397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09584983526346241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.128997013207957, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7533353434125573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7497526992367488, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7176398535837857, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3230494691000487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3868959198304331e-05, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5714166654446315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.008837325426772569, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21503315932456535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.707559791322441, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6003955854278593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.013072287740886, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.926284025286623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0028454005488541823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2470286561207547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.022160024662041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4291767754341397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22678011013949012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.128997013207957, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7533353434125573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2922271045966809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7176398535837857, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3230494691000487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3868959198304331e-05, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5714166654446315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8204664964670214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21503315932456535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9194099588848014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9687745473306975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03878380766845124, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.15599505683139, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0028454005488541823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04375879281929407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.022160024662041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4291767754341397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09584983526346241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.128997013207957, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7533353434125573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8063219630408158, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7176398535837857, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3230494691000487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9797239832914737, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5714166654446315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6362226434452452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21503315932456535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.707559791322441, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9687745473306975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.013072287740886, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.926284025286623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0028454005488541823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2470286561207547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2028968556457174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4291767754341397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09584983526346241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22635442322667243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7783514680192123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8063219630408158, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41386710504369884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3230494691000487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7771814427725948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5714166654446315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.008837325426772569, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21503315932456535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9194099588848014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7326871704697477, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8555762922461064, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.8607000438340813, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5895432601293333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5204208976452802, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8642882494375288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.022160024662041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4291767754341397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18111328510183253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22635442322667243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7783514680192123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.918705301542909, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15985378275784692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6148497217873493, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1811298200433735, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5714166654446315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47241073341526707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3228968235438838, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9194099588848014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.842725601772965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8555762922461064, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1452002020344396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043654848519566025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7958065206763036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1544748636380215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510628155152291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.881155067649149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5897945442366955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5804162894991225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3577043486411847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31954818558517173, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45277681819182003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3296041945336674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.180119719120232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.48929492380255146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9854113334539216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2483191016511688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1938105954380294, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1452002020344396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31885421722052193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7958065206763036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1544748636380215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510628155152291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.881155067649149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5897945442366955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5804162894991225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03685564605657754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3577043486411847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1447194190930432, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23508827899069518, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6400614550673973, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.180119719120232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7687875913826847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9854113334539216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2483191016511688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1938105954380294, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9191524608144499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5252706911372058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9275439099852663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4450991106716384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.178965145114046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.334198724993568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1915617630587063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5162292487103964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4897450556141578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2444512390741069, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0109720832797766, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31954818558517173, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49226915931472703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.427832318851455, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.3858105083446493, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6598809526153554, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6500116798956456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6972434427296537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9579473145304895, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9191524608144499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043654848519566025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7958065206763036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183866141849955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1544748636380215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.383592803041029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1971267775723407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.01869168248380293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4897450556141578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5608427539787626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3224642895159135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04552474271596846, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7377289068832622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.180119719120232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7474439123741008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9592260588691216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8007719755568876, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5351195706031454, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9191524608144499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043654848519566025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4520887001632925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4450991106716384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.01881369013349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510628155152291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.881155067649149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5162292487103964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9357211790712856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08403337833390259, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.518820359007525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31954818558517173, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3198873719436145, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0316176555257215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.3858105083446493, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7523386559859131, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5181990424454233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2483191016511688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1938105954380294, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9191524608144499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043654848519566025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7958065206763036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4450991106716384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.106137234267844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510628155152291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5507491029420388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.01869168248380293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.493277928084186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670081408145552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08356047281694984, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.010243168483873188, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31468288379158404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7377289068832622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8227263016741118, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2148191642913955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.362293690283325, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2483191016511688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6842418228174996, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.219924003702916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9926541155766846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4243677132794996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35496074700586966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.849508479210983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35305518456106566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2817031552403138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15888416955996681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14224504521689826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.009467987281564144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22021796421021106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44107702411858035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10760105890846569, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.724315037618198, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.497361927286517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4664742739013348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0786207573580806, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5896602401044293, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29827762911290545, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.219924003702916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9926541155766846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.231512885625411, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35496074700586966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6880244087066307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7035236603792683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2817031552403138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15888416955996681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4651531886011341, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2298265621380909, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3456943758118596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44107702411858035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16222611718639668, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.605126444427809, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.497361927286517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4664742739013348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.175706958371918, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5896602401044293, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29827762911290545, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9598637887354902, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9926541155766846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4243677132794996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35496074700586966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1601179863730375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7035236603792683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5368959909073254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15888416955996681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14224504521689826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17628502733722556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28143749830962367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44107702411858035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.014413137748013012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.605126444427809, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.110655132041954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4664742739013348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.586071505247542, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5896602401044293, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46375216058719826, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.219924003702916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9926541155766846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4243677132794996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35496074700586966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1601179863730375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7035236603792683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08220373881230092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2817031552403138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15888416955996681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4341034059209228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17628502733722556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28143749830962367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.492472442250539, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.014413137748013012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.605126444427809, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.497361927286517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4664742739013348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.586071505247542, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3045386496666099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29827762911290545, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.219924003702916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9926541155766846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4243677132794996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.012805849690438964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1601179863730375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7035236603792683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2817031552403138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15888416955996681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14224504521689826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7723671423889109, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28143749830962367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44107702411858035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.014413137748013012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.605126444427809, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.497361927286517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4664742739013348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0563276362961733, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5896602401044293, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1518665997404297, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.732981749700607, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9926541155766846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.424441082252352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48783422099450224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.761525984081374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6763902278198992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4466784964912882, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2817031552403138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32502355165857594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14224504521689826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17628502733722556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28143749830962367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44107702411858035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.014413137748013012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.605126444427809, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.5303091828237547, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4664742739013348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.586071505247542, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5896602401044293, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29827762911290545, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3493514826428017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9926541155766846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4243677132794996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35496074700586966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1601179863730375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7035236603792683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2817031552403138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14045793887267113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14224504521689826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17628502733722556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28143749830962367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44107702411858035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.014413137748013012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.605126444427809, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.497361927286517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4664742739013348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.586071505247542, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33668316459890685, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29827762911290545, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.219924003702916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9926541155766846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1217595926280204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6156665650888411, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1601179863730375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7035236603792683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04126519887664193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0254159230715953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15888416955996681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14224504521689826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17628502733722556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28143749830962367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44107702411858035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15722908792918247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.605126444427809, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.4084146990659296, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.301657726900965, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.586071505247542, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5896602401044293, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41306102694242175, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2390157980071812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9926541155766846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4243677132794996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35496074700586966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1601179863730375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7035236603792683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.665588393392542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2817031552403138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15888416955996681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14224504521689826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04297607214452934, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17769003701383163, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44107702411858035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08977585958559009, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.605126444427809, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.497361927286517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1251047272682937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49221166434001695, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5896602401044293, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29827762911290545, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.219924003702916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9926541155766846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4243677132794996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35496074700586966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6033354221818517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7035236603792683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2475862607686579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.336828731408513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15888416955996681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14224504521689826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17628502733722556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28143749830962367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26313584959697556, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.014413137748013012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.605126444427809, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.497361927286517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4664742739013348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.586071505247542, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5896602401044293, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0270640232618655, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7360221050574653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9926541155766846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4243677132794996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22010028138082904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1452198259623425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9609465191352455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2817031552403138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08788339037462914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4445608462736437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17628502733722556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28143749830962367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44107702411858035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0060509619196795, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.794160317264718, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.163104235807782, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4664742739013348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.586071505247542, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5896602401044293, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29827762911290545, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7498310866361699, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9926541155766846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4243677132794996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35496074700586966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1601179863730375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7035236603792683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6716209172025251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15888416955996681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14224504521689826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17628502733722556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28143749830962367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44107702411858035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.014413137748013012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.605126444427809, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.497361927286517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4664742739013348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.586071505247542, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24378782304061858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29827762911290545, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.219924003702916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9926541155766846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4243677132794996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35496074700586966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.977974160725611, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4300275551899713, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2817031552403138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15888416955996681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14224504521689826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17628502733722556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1797785935789476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11239375460097784, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.014413137748013012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.605126444427809, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.497361927286517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4664742739013348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9871409466834764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6377403609871866, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8590842168662463, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.219924003702916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9926541155766846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2379318367368057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35496074700586966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1601179863730375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.804059848553968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2093347297053334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15888416955996681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14224504521689826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.53191846942824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.145235124919379, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45020756746458357, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6092922794702663, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.605126444427809, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4305794315653515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4664742739013348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1045136658651786, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5896602401044293, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5370845150848054, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.219924003702916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9926541155766846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4243677132794996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35496074700586966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1601179863730375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7035236603792683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26241015768716003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2817031552403138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15888416955996681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14224504521689826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17628502733722556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28143749830962367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44107702411858035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.014413137748013012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8480360925213226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.497361927286517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4664742739013348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.586071505247542, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5896602401044293, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29827762911290545, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.219924003702916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9926541155766846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4243677132794996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35496074700586966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1601179863730375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7035236603792683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.720176478302153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15888416955996681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14224504521689826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17628502733722556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4527891028260796, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44107702411858035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7765148723623005, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.605126444427809, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2962751737066602, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6854080042964477, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.586071505247542, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.009962559173151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29827762911290545, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.776872320479716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9926541155766846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4243677132794996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35496074700586966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.782658597629918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7035236603792683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21357615126242258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7272281012239592, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14224504521689826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17628502733722556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06558044493681836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44107702411858035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.014413137748013012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.605126444427809, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.497361927286517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6791134114186927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.586071505247542, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5896602401044293, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29827762911290545, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.219924003702916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9926541155766846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4243677132794996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35496074700586966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1601179863730375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7035236603792683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6657036605745654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15888416955996681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14224504521689826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17628502733722556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6671815993521109, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45463066585621054, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07311260244383685, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.605126444427809, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.497361927286517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4664742739013348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.46959384658527, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5896602401044293, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6187418016447107, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2911871054821531, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9286055843597827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0707303252797099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3329167235785417, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7834341251766825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6536340979579296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5501989830503368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.53914613952409, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05353942092732933, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12540332686995548, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12943786951708883, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9106140260524421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.027858271857059, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.426320059170097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.011840691677756587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03623717534451115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.615901579446374, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8393685918997206, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427233091828864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4703846203091135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0707303252797099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7399807132169278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7834341251766825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6536340979579296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2135157348649808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6505583693659855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7115654498205582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6573963581861979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1732710380936165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9106140260524421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.176659502611553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.426320059170097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.011840691677756587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17297948666989083, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4657169616726378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1836175903245967, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427233091828864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4703846203091135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0707303252797099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.700410339283308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7834341251766825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6536340979579296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5501989830503368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6505583693659855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7115654498205582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1788400147576954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1732710380936165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8525463766473202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.032553818323387, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.463644574565169, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40271039914697154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06711769974821254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.729936684859068, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8393685918997206, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427233091828864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3240516167918843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4703846203091135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0707303252797099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7442392991749407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15717846075690556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0644968051181136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5501989830503368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3898578309350809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4947633545145004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8974994633423735, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6855822918413614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1732710380936165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9106140260524421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.680098564904531, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.426320059170097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.011840691677756587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03623717534451115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8849152348606208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8393685918997206, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427233091828864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4703846203091135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0707303252797099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5961294568026605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7834341251766825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1036036359203358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5501989830503368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6505583693659855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8040009230723728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1788400147576954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1732710380936165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9106140260524421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.176659502611553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.426320059170097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.011840691677756587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03623717534451115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8849152348606208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8393685918997206, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427233091828864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4703846203091135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3392672052368176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7399807132169278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8633233435375902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6833273094863384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5501989830503368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6505583693659855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.135427728318703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1788400147576954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1732710380936165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9106140260524421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.176659502611553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.426320059170097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.011840691677756587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03623717534451115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8849152348606208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.027464545504184867, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427233091828864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3363668112189355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0707303252797099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7399807132169278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1741693888661904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5879268760474661, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5501989830503368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6505583693659855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7115654498205582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26611527371812865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1845048279318271, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40373232146364113, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.176659502611553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.426320059170097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9473404253196687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03623717534451115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8849152348606208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8393685918997206, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427233091828864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3248800901364217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0707303252797099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.012907587108982, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.218918368338723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6536340979579296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5501989830503368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6505583693659855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7115654498205582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8468633993983414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1788400147576954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1732710380936165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9106140260524421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.3807431752377237, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.426320059170097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.011840691677756587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03623717534451115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8849152348606208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8393685918997206, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4982938358840716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4703846203091135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0707303252797099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.363645209358798, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7834341251766825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6536340979579296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5702965789327253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6505583693659855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7115654498205582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1788400147576954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08064631684500156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9729399239418147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2990427500362745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.426320059170097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.011840691677756587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2879643321007324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5965222980519438, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8393685918997206, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427233091828864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.628430236892713, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6157384216348888, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7399807132169278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7834341251766825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6536340979579296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5501989830503368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6505583693659855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.206980615797978, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1788400147576954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1732710380936165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9106140260524421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.176659502611553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.472634616220887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.011840691677756587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12296177381178215, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8849152348606208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8393685918997206, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427233091828864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4703846203091135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0707303252797099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7485983067094206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.037126137139906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6789508592661735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9821680008796891, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.754635443075443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7115654498205582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1788400147576954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1732710380936165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9106140260524421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2302344001458394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.426320059170097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19334113156361754, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03623717534451115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.015917980941796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8393685918997206, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427233091828864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4703846203091135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0707303252797099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7399807132169278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7834341251766825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6536340979579296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5501989830503368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6505583693659855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2072302130400745, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.25915289824168913, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12992522115223715, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9106140260524421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.176659502611553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.426320059170097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.011840691677756587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07867902512206107, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.709216224701745, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07633058674988369, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.196943945458211, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3548565005204036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.247965451623054, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0707303252797099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7399807132169278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.751010023799868, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3235445691209269, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14305745355446242, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6505583693659855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7115654498205582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1788400147576954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1732710380936165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9106140260524421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5832972810342674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.426320059170097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.011840691677756587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03623717534451115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8849152348606208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8393685918997206, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427233091828864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1842000280515692, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4703846203091135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0707303252797099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7399807132169278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7834341251766825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7403321027291108, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0183258890712799, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6505583693659855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7115654498205582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.966824201524159, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.25680096372289374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1732710380936165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9106140260524421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9445236153415106, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.416545959193286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7494913095929616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03623717534451115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8849152348606208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2969381172231822, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427233091828864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9088453279492246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0707303252797099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8131988731073279, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7834341251766825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6536340979579296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5501989830503368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6505583693659855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7115654498205582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2717859629063384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1732710380936165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9106140260524421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.176659502611553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.426320059170097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.011840691677756587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2851754428123315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.109525137903984, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8393685918997206, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427233091828864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.7160282899249912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0707303252797099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.708935909232612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7834341251766825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6536340979579296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5743774246388306, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6505583693659855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1342523465727026, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1788400147576954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16353334531352676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16117335744565875, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.176659502611553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.426320059170097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.011840691677756587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03623717534451115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8849152348606208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8393685918997206, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427233091828864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4703846203091135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27028458435907954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8802736292165676, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7834341251766825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9902048618011525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5501989830503368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5240637287546382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7115654498205582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5332326731777925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1732710380936165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.741962432445833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.176659502611553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.426320059170097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.011840691677756587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03623717534451115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8849152348606208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8393685918997206, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427233091828864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21769646466031656, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13449785325482544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7399807132169278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7834341251766825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6536340979579296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23178839906658072, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0613926273544227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43096772825140395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1788400147576954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1732710380936165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9106140260524421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7592998557754562, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.5744550665566415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3294414889935351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03623717534451115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4200442027391837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8393685918997206, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.427233091828864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.09382069751536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0707303252797099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7399807132169278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.222552725611777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.088349354810307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3010605982999248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6505583693659855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4233257954671077, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1788400147576954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1732710380936165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5615406296010919, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0294472797252587, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.856613829435887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04809521894885563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03623717534451115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8849152348606208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8393685918997206, enabled: true}
species:
  - id: 62
    best_fitness: 10
    last_improved: 38
    created: 32
    members: [9902, 9903, 9904, 9905, 9910, 9911, 9912, 9913]
    representative:
      id: 9878
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.31113050699324, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6691337844368213, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.308657099816042, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8797118077700333, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8590194197051035, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.3902934879039337, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5038056636100858, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.5438224202309438, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.3073859642279393, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7254379092477832, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8795306460623455, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9341915613745637, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.13062659515643482, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.3558398826528073, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.8430941441245183, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.08265694036513431, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.888995299177977, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5951915401804453, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.41730458556431316, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0708710662823813, enabled: true}
  - id: 162
    best_fitness: 8.32894891315426
    last_improved: 96
    created: 77
    members: [9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923]
    representative:
      id: 9816
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.0542000235382365, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.948790567993193, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.333272356064459, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.1978991493441065, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.1847322397293176, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.39330528821016064, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -4.702845204594674, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.38430569792098823, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.37112555655893753, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8544303929372735, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9080500301514292, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.068927860886729, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5017852755086455, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8346401989682606, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.280600848078874, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.15650440360947515, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.023483018203057426, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.9291512629734775, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.06502556074224453, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8122703805485583, enabled: true}
  - id: 172
    best_fitness: 9.782229203804164
    last_improved: 85
    created: 82
    members: [9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9938, 9939]
    representative:
      id: 9835
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.5665132355795643, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9951851254661516, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.6220316942528876, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.5653816116728585, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.5344516129116323, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.05740128064931034, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.392673090676541, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4483203122456382, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7412852682196716, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.16010706076237535, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.3168015781370035, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.0161754627004118, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8654780524939156, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1057573043871676, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 5.443083703432218, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9735055861607094, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.05471710219594622, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6391325406321409, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.7686407826163002, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.935472994480095, enabled: true}
  - id: 176
    best_fitness: 8.860179361667033
    last_improved: 92
    created: 84
    members: [9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980]
    representative:
      id: 9851
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.396607236362953, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.486881114942841, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.177466990102722, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9118896287298437, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.1601179863730375, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.338837228407085, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.224512164547531, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.7947796992119311, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.15888416955996681, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.14224504521689826, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.29767228232683673, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5326337878316509, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.44107702411858035, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.014413137748013012, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.605126444427809, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -4.352285169764748, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.4664742739013348, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.586071505247542, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.294257604091934, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.209920801230447, enabled: true}
  - id: 191
    best_fitness: 4.739272247717276
    last_improved: 97
    created: 92
    members: [9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956]
    representative:
      id: 9859
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.926284025286623, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.0028454005488541823, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9673273675550436, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2470286561207547, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.022160024662041, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4291767754341397, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.09584983526346241, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.128997013207957, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7533353434125573, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8063219630408158, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7176398535837857, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3230494691000487, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3868959198304331e-05, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.3024225183967497, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.5714166654446315, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.008837325426772569, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.21503315932456535, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.707559791322441, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9687745473306975, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.013072287740886, enabled: true}
  - id: 194
    best_fitness: 9.782229203804164
    last_improved: 94
    created: 94
    members: [9957, 9958, 9959, 9960, 9961, 9962]
    representative:
      id: 9891
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9191524608144499, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.09167161442287228, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.9275439099852663, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7237530593564837, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.6775255173313808, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.1335973555225953, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.881155067649149, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.035533348108742424, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7093903337840806, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.22131727802252812, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.0109720832797766, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.31954818558517173, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.49226915931472703, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8631626579137163, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.3858105083446493, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5828868688151162, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.32101531866447464, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6500116798956456, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.025173738430209, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5351195706031454, enabled: true}
  - id: 199
    best_fitness: 2.618301634190065
    last_improved: 98
    created: 97
    members: [9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9899
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.427233091828864, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.49765221035666096, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.4703846203091135, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.0707303252797099, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7399807132169278, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.7834341251766825, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.6536340979579296, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5501989830503368, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6505583693659855, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7115654498205582, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.2594266471992255, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.1788400147576954, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.1732710380936165, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9106140260524421, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.176659502611553, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -5.426320059170097, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.011840691677756587, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.03623717534451115, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.8849152348606208, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8393685918997206, enabled: true}
  - id: 200
    best_fitness: 5.131127131929549e-22
    last_improved: 98
    created: 98
    members: [9900, 9901, 9907, 9908, 9909, 9914]
    representative:
      id: 9805
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.344772709523343, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.3516613005479226, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.611640365733189, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.4769795899997364, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.5792543854738503, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.8703100047039873, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.2791811776403756, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2518554753185616, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -4.259312258835464, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.0018816520725239982, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.979070172827119, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.07034107369940368, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6127210248290743, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.21799633460915843, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.55501498856979, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.10331499563559948, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.48623648093865335, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.3978571503250425, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.4000931612091643, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6055216372792794, enabled: true}
  - id: 202
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9906]
    representative:
      id: 9906
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.631774654000085, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.349305829237421, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.4130933150658085, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.6913739749703796, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.546181620094471, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.857265680115557, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0501122403384109, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -4.501005993608864, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4615306894137404, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.45258029718265236, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.5334633289535702, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.13062659515643482, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8137520562037143, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.5605660387575746, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.61043080618906, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.2747654720160262, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.8565167886670126, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8991015713869381, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.07552070272484424, enabled: true}
  - id: 203
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9937]
    representative:
      id: 9937
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 4.202851128076332, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.9292554898400256, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.5968531870802334, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2362578212874291, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.2482799483130376, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5178296662731598, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.392673090676541, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.3777440350420332, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.39748926918663985, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.1015013237708242, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.5060629454081775, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8928430326165817, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.2132957496229086, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0140992117497507, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8917339267568052, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2736374568586974, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.3669578330206753, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6391325406321409, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.6743633024820233, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.8230229902701869, enabled: true}
champion:
  fitness: 10
  generation: 19
  genome:
    id: 1907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.102641956864029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3012287378730407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7832514352681985, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11192952206804241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6161554803050457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30737431242277646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7847011135386546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2173321622934528, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2412444870108075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.387530081097233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2025723815562792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2976958791649873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7976497455057978, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0934311893862785, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.086535164816163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2341284788832008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1327452367176708, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06912956359471592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2322305931179334, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.1918044406011834, enabled: true}
history:
  - [0, 0.38198111833057735, 0.0038598638934749683, 0.038003940177095644, 0, 9, 3, 6, 20, 0]
  - [1, 3.735869770000318, 0.09483020515124696, 0.49451452229121023, 0, 119, 8, 6, 20, 0]
  - [2, 3.735869770000318, 0.10182463465949809, 0.5118365932501192, 0, 200, 7, 6, 20, 0]
  - [3, 3.735869770000318, 0.043122055016454955, 0.37294127372284736, 0, 300, 11, 6, 20, 0]
  - [4, 3.735869770000318, 0.05389957473053759, 0.37986261074713784, 0, 400, 8, 6, 20, 0]
  - [5, 6.9583886056280155, 0.17040922525559324, 0.8069688999667552, 0, 560, 3, 6, 20, 0]
  - [6, 6.9583886056280155, 0.14917418754324627, 0.7877546324476787, 0, 657, 3, 6, 20, 0]
  - [7, 7.743132151237904, 0.24035631060084803, 1.1108818717839248, 0, 721, 4, 6, 20, 0]
  - [8, 7.743132151237904, 0.279311444746736, 1.064100606328743, 0, 800, 5, 6, 20.01, 0.01]
  - [9, 7.743132151237904, 0.251707655668272, 0.971358208908286, 0, 900, 5, 6, 20, 0]
  - [10, 8.002244892333254, 0.43041087331876765, 1.3780092217723667, 0, 1031, 2, 6, 20, 0]
  - [11, 8.002244892333254, 0.35016546757528916, 1.1867451640205378, 0, 1100, 2, 6, 20, 0]
  - [12, 8.002244892333254, 0.2659425855240616, 1.0164888006033643, 0, 1200, 4, 6, 20, 0]
  - [13, 8.002244892333254, 0.30704621442234603, 1.0213676108940668, 0, 1300, 5, 6, 20, 0]
  - [14, 8.002244892333254, 0.4037216361612988, 1.2783431695229786, 0, 1400, 4, 6, 20, 0]
  - [15, 8.002244892333254, 0.36605894493400626, 1.037682125753363, 0, 1500, 5, 6, 20, 0]
  - [16, 8.32272167401862, 0.48433452856103754, 1.4570054440811309, 0, 1658, 5, 6, 20, 0]
  - [17, 8.32272167401862, 0.5104431521201875, 1.278156788667467, 0, 1700, 6, 6, 20, 0]
  - [18, 8.32272167401862, 0.26025362693870685, 1.0271650697299008, 0, 1800, 7, 6, 20, 0]
  - [19, 10, 0.4152273743399849, 1.4979101196082272, 0, 1907, 6, 6, 20, 0]
  - [20, 10, 0.29518471499241206, 1.363434699519411, 0, 2030, 7, 6, 20, 0]
  - [21, 10, 0.4558215947198731, 1.392462048884774, 0, 2189, 8, 6, 20, 0]
  - [22, 10, 0.4581483850482337, 1.5565805619607098, 0, 2245, 5, 6, 20, 0]
  - [23, 10, 0.6031832254517441, 1.7942602495185418, 0, 2375, 4, 6, 20, 0]
  - [24, 10, 0.5750653042104595, 1.8808253088495983, 0, 2452, 4, 6, 20, 0]
  - [25, 10, 0.6737153451714682, 1.904324289486936, 0, 2574, 6, 6, 20, 0]
  - [26, 10, 0.5062736463612102, 1.8725107308625686, 0, 2671, 7, 6, 20, 0]
  - [27, 10, 0.5393029062730896, 1.8454777806681475, 0, 2709, 4, 6, 20, 0]
  - [28, 10, 0.5947370585972593, 1.7930906532135695, 0, 2800, 6, 6, 20, 0]
  - [29, 10, 0.34182408373613266, 1.473497120896125, 0, 2900, 8, 6, 20, 0]
  - [30, 10, 0.5507840498902309, 1.6385165292540496, 0, 3000, 9, 6, 20, 0]
  - [31, 10, 0.4146392345012176, 1.4959921099530957, 0, 3100, 4, 6, 20, 0]
  - [32, 10, 0.4170282859312922, 1.5223944468289698, 0, 3200, 8, 6, 20, 0]
  - [33, 10, 0.44160562822985727, 1.4846793775264888, 0, 3326, 9, 6, 20, 0]
  - [34, 10, 0.6646043157264867, 1.7870735823182171, 0, 3407, 8, 6, 20, 0]
  - [35, 10, 0.39952080449149713, 1.4484752387039825, 0, 3509, 5, 6, 20, 0]
  - [36, 10, 0.5364978311874045, 1.6214037808441153, 0, 3600, 7, 6, 20, 0]
  - [37, 10, 0.6910577399876775, 2.1348853362950355, 0, 3739, 7, 6, 20, 0]
  - [38, 10, 0.48566948764569917, 1.6055252178745234, 0, 3853, 6, 6, 20, 0]
  - [39, 10, 0.49715263510797947, 1.7378009079010899, 0, 3914, 8, 6, 20, 0]
  - [40, 10, 0.497715897752782, 1.4976927572851408, 0, 4025, 9, 6, 20, 0]
  - [41, 10, 0.43642636230372495, 1.564146479486781, 0, 4126, 11, 6, 20, 0]
  - [42, 10, 0.3780842799189494, 1.4692018706491696, 0, 4226, 7, 6, 20, 0]
  - [43, 10, 0.2751359321169883, 1.3515596120230668, 0, 4300, 4, 6, 20, 0]
  - [44, 10, 0.38891033794294794, 1.687623519867065, 0, 4400, 8, 6, 20, 0]
  - [45, 10, 0.2074136670719306, 1.3323158051446113, 0, 4500, 8, 6, 20, 0]
  - [46, 10, 0.3026514632457636, 1.377814844286663, 0, 4600, 9, 6, 20, 0]
  - [47, 10, 0.3294036066101193, 1.380125291221492, 0, 4700, 6, 6, 20, 0]
  - [48, 10, 0.5142397004517028, 1.7194498676046943, 0, 4800, 6, 6, 20, 0]
  - [49, 10, 0.5128800122178633, 1.573911431348722, 0, 4944, 9, 6, 20, 0]
  - [50, 10, 0.9527718205672902, 2.041980104241695, 0, 5000, 9, 6, 20, 0]
  - [51, 10, 1.1617984256592377, 2.361826629233941, 0, 5100, 7, 6, 20, 0]
  - [52, 10, 0.8503553579736968, 1.7614540003282042, 0, 5200, 3, 6, 20, 0]
  - [53, 10, 0.8471141733788646, 1.775734169185649, 0, 5300, 3, 6, 20, 0]
  - [54, 10, 0.8382641134375541, 1.772783480186476, 0, 5400, 5, 6, 20, 0]
  - [55, 10, 0.8105010965222624, 1.7346513511369497, 0, 5500, 3, 6, 20, 0]
  - [56, 10, 0.8299182885441614, 1.8635732389218411, 0, 5600, 5, 6, 20, 0]
  - [57, 10, 0.6562326505098519, 1.7500540758189034, 0, 5700, 5, 6, 20, 0]
  - [58, 10, 2.2350797451329787, 3.5932577775567243, 0, 5800, 3, 6, 20, 0]
  - [59, 10, 0.8685366487720287, 2.250512551782181, 0, 5900, 2, 6, 20, 0]
  - [60, 10, 0.8777469072080861, 2.3030585502798053, 0, 6000, 4, 6, 20.01, 0.01]
  - [61, 10, 1.031770330611056, 1.8010095322190036, 0, 6100, 4, 6, 20, 0]
  - [62, 10, 1.049195583829562, 1.8080686837711644, 0, 6200, 9, 6, 20, 0]
  - [63, 10, 0.9133509076758664, 1.811058854582374, 0, 6300, 7, 6, 20, 0]
  - [64, 10, 1.5845134920670143, 2.655574850231021, 0, 6400, 7, 6, 20, 0]
  - [65, 10, 0.9877820972027803, 1.9276253535495842, 0, 6500, 3, 6, 20, 0]
  - [66, 10, 1.400143323525781, 2.506929272546926, 0, 6600, 6, 6, 20, 0]
  - [67, 10, 1.3427224809271296, 2.230819362749792, 0, 6700, 8, 6, 20, 0]
  - [68, 10, 1.2888535016179736, 2.0561800931477405, 0, 6800, 9, 6, 20, 0]
  - [69, 10, 1.5653686933478514, 2.408747370001224, 0, 6900, 8, 6, 20, 0]
  - [70, 10, 1.7621806581896595, 2.936838718554215, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 1.5059035464909198, 2.5312435197648826, 0, 7100, 8, 6, 20, 0]
  - [72, 10, 1.363585266164072, 2.239169358128853, 0, 7200, 7, 6, 20, 0]
  - [73, 10, 1.0250699032580541, 2.0867854931592436, 0, 7300, 10, 6, 20, 0]
  - [74, 10, 1.6018874863430173, 2.4060321880065674, 0, 7400, 10, 6, 20, 0]
  - [75, 10, 1.4455432734587805, 2.4892176130386603, 0, 7500, 7, 6, 20, 0]
  - [76, 10, 1.7206189141166826, 2.340807984896784, 0, 7600, 7, 6, 20, 0]
  - [77, 10, 1.6811076015100186, 2.3303066202237033, 0, 7700, 7, 6, 20, 0]
  - [78, 10, 1.5972828430121655, 2.3780540669847756, 0, 7800, 9, 6, 20, 0]
  - [79, 10, 2.0037356629767067, 2.566224720970824, 0, 7900, 9, 6, 20, 0]
  - [80, 10, 1.3396358836392543, 2.202447115295279, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 1.565562720871581, 2.4108464214140257, 0, 8100, 7, 6, 20, 0]
  - [82, 10, 1.9089628904950902, 2.5930287784196366, 0, 8200, 9, 6, 20, 0]
  - [83, 10, 1.6540756235124825, 2.6479494432378727, 0, 8300, 9, 6, 20, 0]
  - [84, 10, 1.718025456139481, 2.5108080222505724, 0, 8400, 11, 6, 20, 0]
  - [85, 10, 1.4168473603558442, 2.356315488197642, 0, 8500, 7, 6, 20, 0]
  - [86, 10, 1.7333377266722096, 2.5956773125352868, 0, 8600, 9, 6, 20, 0]
  - [87, 10, 0.9440562031284937, 2.0512928659253595, 0, 8700, 13, 6, 20, 0]
  - [88, 10, 1.3616835094135695, 2.064478672692346, 0, 8800, 10, 6, 20, 0]
  - [89, 10, 1.5737382441026844, 2.418688834364684, 0, 8900, 10, 6, 20, 0]
  - [90, 10, 1.318246770286928, 2.240509698272909, 0, 9000, 8, 6, 20, 0]
  - [91, 10, 1.1724881923333001, 2.147761128175138, 0, 9100, 9, 6, 20, 0]
  - [92, 10, 1.4558006014673013, 2.471937543391571, 0, 9200, 8, 6, 20, 0]
  - [93, 10, 1.2799698729548903, 2.432600362532431, 0, 9300, 8, 6, 20, 0]
  - [94, 10, 1.2809064369329684, 2.169389416045664, 0, 9400, 10, 6, 20, 0]
  - [95, 10, 1.2445047157753977, 2.1684755491992758, 0, 9500, 10, 6, 20, 0]
  - [96, 10, 1.4752128205586086, 2.319179523235408, 0, 9600, 8, 6, 20.01, 0.01]
  - [97, 10, 1.7897518125519756, 2.5013935165626493, 0, 9700, 9, 6, 20, 0]
  - [98, 10, 1.4489673580765154, 2.435648405719846, 0, 9800, 11, 6, 20, 0]
# checksum fnv1a64 02b2400a39c9e5bc
