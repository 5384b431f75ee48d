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

rng: 15670783300644502295 16819587687266718752 11645898290485747256 13024487714463321871 9092936841529304664 9754586418791021275 6588486631755801625 16569570671632020291 13992808632803503125 406036087615006149 3562549528181116812 4525693335233566574 6480891597002950666 13540663112547727487 11437920885464504984 3995060093986822461 12573179743250176883 17377043781169276904 12220710347561561135 13652002226424867286 17990581165356068599 4939288636720254933 2343491830410180350 2582625791790621068 3465169034305069608 6364463098143650225 718502064968558053 10691823618720806078 2742241059815323188 14359111855131447344 11785423121044965246 1426403559562681773 10091544353196805833 15549122659234943615 18329777530796035246 5106506008237282185 570941426436475568 2842604878240966405 12322942569597233284 3399584403599883473 9552632824116192531 9815659031949446999 1797900679142770503 17830185087764428930 16911168216317565840 13444495226990256490 14256286381810561233 15253623198663079009 16366416206808563132 14604745131504453908 695163129228510086 5375224790389581414 10689469552649065018 7212361719088683543 6218680855403375344 13450470186299236989 1919975481055373133 662437300011596681 17402674023268899076 11882483760463129492 10551787445814492398 14232047884202334518 12575731548379169324 17634077665224436497 18281739558791395835 16187765812896166807 1142762344025371337 3836384816236057659 16173207014886373661 12863890720384224915 4799049773098588562 2390195486018888880 17819897997624208045 10317615960928238703 15171109381870278968 4943118084340891888 11875312356881100855 15994196992485503824 15745574616153261034 10352323444169622244 13491753170597233042 11732802365521564515 1367642040457964624 9725865295789643964 17457307450044426341 12882669576373973588 12759638054173809006 7947495016612223506 16475189396052662545 17381086243159053236 12359886515775627819 16005554971913211947 11396570394672259082 9779808929662674153 14823259855580780691 4348953170534200880 11215734739207030003 14474794214060175575 5209736115352811035 11765907818403993201 8894435448869268136 17698529829440020915 13831520651059448381 3034649350954471558 10285697137448455869 318189729450537818 16690919893830289471 17647979135139824424 7398249302370988980 7364021991553054645 13868107071946431207 17351758715532726346 15680796539393673837 1658082192542989387 14133996662702449870 17636156686747994896 7972096661572911299 16616018830969312877 8670033001179166383 15383215030859928822 2307200933635489315 2902202926569364870 10406902462763043985 14475241690485972488 7474697709449516932 6489003222257992811 6182688923783291108 17502691279180053399 11391171199969122047 4250948623005482488 389045359719234003 7457975549389914738 2698156872392060634 17241083468962178760 12429914516174987398 12153895113889248231 1535910374772255184 16044373871236810146 15138577331924770109 16944997982063213417 9271068116844078186 9972000149900888328 17093120303439734332 13762817357936196078 17432853115974615471 10459603969482943482 17637695647314608829 10900541991756101312 8916009208270381182 6963183521417975020 10497665408940575499 1921308461267767164 7735122647839559632 3113934979258109846 16026328527328393527 13631591884956837553 7703750025430737190 15534165790490490641 1134074313722699994 13641500797836598934 4819235796814494597 236618220383374896 14241229595859381508 1081029080394860054 10792222336152016625 7240336537287049717 9114938969678703401 13395816074546339242 521756157725802693 17560294146257054610 16709593580134521269 15054703751590319696 11983547880069975694 696720423790401388 6175445973097775123 7754939923360718143 2915337353186491310 15837498410056710743 8551322763027381810 1645902080006057529 16607880685135434610 5195756538169851227 6664778946094850674 12579841834486935912 822735316681956200 1869735149117245829 3770534610707616620 16516614674326252330 6806811429091188893 9795780102529999382 18343744374082953800 8636710133844810600 5909271143432443243 7983898333623486574 5755233151915502512 9394350591566986885 12652085865928854883 6776069112090679169 16300738652494917147 9601332021632409427 6665684240897045673 3380959748790103123 10954387904812525450 3977534474322199329 16214684869299982302 13324714214833374112 10284722710600867850 8686921340195460372 13607953445858811983 15399843157308572021 14235284476121530098 4228066085840000411 14460590449930809046 15047592870058511740 11348749849628623768 4023874436033916800 4899385004583017144 5978903294507670299 15480419973985201652 16865681785049336892 11798215489142770756 12741803786541948922 11655793634797097669 1616989296085300061 7385968221056913075 7229575801274347025 16357786305773755286 11268948167694087001 15517894372442270018 17230331443993915670 8454444563245684137 1239817609637148777 6825431841667134199 14847320930744333275 560294584530958325 13940263243545731300 7442928740159501210 14273587350350374122 9821501755850758172 2372793961710830326 6739638516997660127 9330961008771526369 6698063943601047260 16686264779584350314 3712896907189654765 15686475112052501877 1818150187685282613 3090222145661412676 9962720050200326502 3916367477507555345 13694322198231129862 9353354905966606102 12065834121402764568 16966633940951053647 11659552789235487548 16846585753503574496 533572457614791069 9247981798633445816 13097002968416789138 12277982033698666627 6033545613017102552 8727398083530572222 11721766818056338654 10067008688074697751 14067906260207548824 13835672400046207788 18251574496822991607 11525416845972060008 17143001717244652638 6453666963730548054 3897241980984305003 9926352413385399393 8839057447065877702 5226837977051792174 3535751647294382951 10811514217248239225 2482368863202105571 8687303765054811076 10601404160192030381 12668853358734502584 9040881679198842843 571172804435685892 774322350876340204 5321512697621365151 5489514006009099700 3449890107887397948 16658152080193762420 16250509892897245985 14285257340024716299 6881533155640293808 13442309048263558801 5726176839132038857 4557967936044302670 5467170744490065099 8577927029217885310 6814397170100110810 15343390960635665957 12778083303857557961 15898491086190393 5616604208848726611 10844158463930799422 15219742385052705076 6985953148690217275 18385657404945971309 17598745075110456631 3872780878132720297 18055338026689038769 7115263842491941686 1196460559133642660 11810506055988937539 18286727953586521349 6519376331716805331 259
next_genome_id: 10000
next_species_id: 1
threshold: 6
innovations:
  next_node: 7
  next_innovation: 10
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9]]
  splits: []
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8061467834586797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.834498816403684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6857102786852898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8662155116523242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16722610324873366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5594261003091892, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9963409877037943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5697666234980685, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.039270094471274275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7305339361929841, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0691115217672511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8772263765105901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2373567447415268, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6241767943105354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3846794904216544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5481541194654216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5246389101622952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3386647430438947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7462410865910811, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.019350019451456646, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24793505133128524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7117451458618862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0201776477112523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6703996242235641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11355644572636336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16749095298672922, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18892195179243876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6510050203149407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1660509755859747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7569247192907755, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5985381976951831, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.571512893543503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.419906824417847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08033072106966488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7717683515853353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22250056630860549, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7000897684899055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5423565182052206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04526441039546203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4410330286075004, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16889378878348404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1460999760941697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40721418921355257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6024384554855813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26469077840394806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.780428736343749, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12909871634656467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.512424616968892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6225793744165318, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07848106442738212, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06883385872856551, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5255581371834546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7674382608629604, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9258851965980772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9297045456981636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5853294849162389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.40951954565619686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.009422392643395394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48598111969256963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9579207713695934, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8961953111723113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3708522742772191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.654445555563693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7935904948561467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4661732989311811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.848496884823132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42686887079233715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7592435696491275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12465929844615675, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.580067065164344, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7651220368105449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7047451372335498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5348824411863664, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.025078261180030426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5981877056016403, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45125894611080386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4512093748763999, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5628280048812904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8939780516922933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9901585072893959, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22754726236155065, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6265549515680158, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6664337802845739, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3594708401083364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.40862001820666527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3043576943362394, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6220007803406447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24745814933094912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8583703717552635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8903070941188369, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48137152216641454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27416843858860074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14796540753057874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7659360025949846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.534653945917736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5197231558615907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37631493886172995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9465526574912977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.40426218262619384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.668945087397312, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.902364352294837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18326980238752122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25438626590940205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48743481500522345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2047493855024971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9253278863634549, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13612211645871564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7730559115279754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05132419101541674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7628264676025542, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03564529458371801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1372293347041138, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.744319843056654, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25138558607979955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1366639431530594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9236130560695024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05865791638330875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.870232784548036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3705165033161466, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7393155129467737, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5588907335883471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.903254334588431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.704074497044014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6271325263687082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.007486988597693145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3828663588300276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.320106809258321, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43437883576502845, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6248394561630928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9433635530758697, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5645854329920503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2414481964935964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16796777244273087, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24267598633120713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6071047706006825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7618429727893363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4273440869338003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9451025401177775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8179231074070319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7728715203016867, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9052335296286074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2565632682638388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.46606716118752645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4015720731040646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7774756261066882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6416360673904777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4118423446246313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.038212337062136115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36218075263020455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3691065670083957, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06982064549523015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9426350726449173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15056290567778752, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8451089376605936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9301843896738067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08919390384641823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4590116336580319, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8736411066756307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.76470964021743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4366730312571987, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2035369714768709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.52333415541663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32922458490005213, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38358331419313973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7469813213990284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36449898203712117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19894728781294435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15010114055331814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9723279423648983, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22779110005110703, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9025174483728649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04691234093799057, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9920728270956138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7946837476498321, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2008561663553745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8716545683343087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16611486143610055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2606094387418447, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7742057719170685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9009213103782423, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7513104355263764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19958515303349866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7099908843271816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48814884154696436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.553078800572439, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8304066701737463, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2275358415718045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7021623994924324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32293507557694223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9727450243598281, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8969500739276832, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3468253813186888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1816837229782895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2929966507881141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47025088157372674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9135756285351777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.44578830018140647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6118681587626977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4569986984015686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37512703892358035, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4214344414361073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8432838478272329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3323240378489909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8762882968015058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6983830418585018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9453646393351627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6352101188923847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1963516440516675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6072489399981889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5437785153968939, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03752958127120287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3139645283918222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3540848995530881, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3606483873462394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04941825586328963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7076638994582725, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8915524959519687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9712074575254055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3116436042115318, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8802439603174721, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2180579467579009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3898855624961943, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9249787999893861, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9365756226670683, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.810833076370227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2606645708810027, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7391650087024022, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4046997665503804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6154742533413773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7968299117596236, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7969125116396631, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.574565584016852, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43530937989809404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19091837602828865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27799046097702695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19455363361793476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3186070842790847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9473733312248553, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1551676875832022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06534560085166308, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31010325803288086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5778797297108327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4313206368126472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31792839686073404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29955721809066094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2517013488067379, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6641545730689864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11259386730406962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35964380096066284, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8362600681031247, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.05274699344120415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04198423312835042, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7672311111306263, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.357816179699582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3318489926051289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7426625101240916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8719082842948433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7547931907591716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21758963973058387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6556432086919242, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4009886937378102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9429484247381217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6190708977406925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9732603469296397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8025184887504695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4247848077914653, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.009320472878464381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3656613979451113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9958384161803762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.731881106721463, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.874255872480636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8052840055768196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33260848065163384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38022064734091465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5232128812980485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7749534404382297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4179891624000678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4463408023223525, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14700989238008177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5308541854654178, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8418799844268976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20772969961196597, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2758882118566446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.464260279793127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6697710202240108, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28717349226989564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9362163289467573, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33508350769064954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4800935910130748, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47565404714457626, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8753069468619459, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8807286942392099, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6458393786661085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6752455825719554, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45770997456495754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8161724227140574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28537975607390376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6951259143289867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6672824976598564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7368040176682942, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9926579005985652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10140071983166643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2609204508770151, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11582656083987408, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2658026392517683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8005317696709722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8183865835788082, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5249269736586788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7248391958690164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0041318678363448935, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26671126924029287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1458637224846424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44708696065329745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20404690052271146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8069513953458134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29589823001973614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45616121839473034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19170670266818535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.59238857228741, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22492031081442643, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10947243967086218, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4682699094463303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25867428892299915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3531517406049647, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1775915344606871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49154758234444085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5167517047180814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9628889525214783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0770457693332971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47880349121288734, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5685219088555646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8544494665963196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9096383930981862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1831604050013773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44335018958764216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7971486571467208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5334694710370882, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6213370512295842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10421854922527252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5738617823751415, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.587484813811054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2545926094995312, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5665202518820356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.011126273398660569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3134666924186953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6495219296789256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35953436970910246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2970180700799854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6106915855029211, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3426214072036482, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7643091392990744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7061940825016111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8849163210454394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33859159778261905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5453564989278818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9064836964185699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12515142038061633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.392722623478881, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3665744822095236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7895157577524097, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7834109174089967, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0952561224703552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6846948256965639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3680502248668025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8831305847394477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7398470360203573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6892944995328913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24478789388656397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.920882492422368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9023569994209939, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9003393035112717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.34739605809924545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23597817814962951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2375091220904677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7330183497523419, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1818943440594214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24167913907965177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8148976868317892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2425223364702156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5261564487614687, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8237913282842326, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5985673147525332, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5103594496843262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8695773152108672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7939684966893896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8301584435815703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04453270659853947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7484671597550028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.764732770209219, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8514361994336694, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4150723297018839, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.010113181843818708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5518665409126393, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1928788235751977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3367891183362275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14176095283122936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5408763840144131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8632498426888102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9484492521806238, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5254667667744621, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5640867801656531, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6211791645903064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4752168544810724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3143714657570782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5549396462534804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37053244548530273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2840107708384263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8005519750084555, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961367732096322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5168259558534694, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28328311599687805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8343234495963503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9009301265118121, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1742796298294873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05224399362100551, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3629633315630898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1514919769037566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8371020240949643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.725137460621275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9440295549574735, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.039449458132152504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9577876191910906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.000559167806455596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4882627589443813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08246267895775294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20046917428162492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9772099807285506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27817390970075606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06248924901199526, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7894562522361694, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37435698923027383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13401826521588278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5917515850877311, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12763137224691223, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48581518985075767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6576957227248299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7998964178058146, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38001666140953083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.379827027286159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.666777662832063, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2962762205263332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7132463822844939, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16432469361770874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9606642620728953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4991982502573471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9239175554653933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7169560584296777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19695513526941943, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6686120894974736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6416297792360584, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9576248682811581, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5791958768510734, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28394605462139344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38154975813833736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9318777537321152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5730800294900342, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9376871981588948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3892722291517621, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5139913401660168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7406259344550756, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6912455708670415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7767956629206343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8467471398640118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8339261612439153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.367915541330762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44663957360265494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33888119977973985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37914920826573906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1075060405991013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8474430945443645, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5921552422717862, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7657202984609646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3346480806293919, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7427498827860903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8510820774153038, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15839596365086828, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5924504338084327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6350991149238334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8346267706837747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17930416849930353, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8274380854455154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.28071239051934427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028774322084424098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46746155376890197, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06489494598098822, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5175813027949732, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47234462211864514, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6877684890679567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6618248230328181, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21582615717867104, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.155365298764504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25864273604522436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7764741809669171, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8805477825704311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42946511700781076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26971861097912564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9777771107263113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9083411898074827, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3595207376780165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8646536532645106, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7179228892554816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5684238410010005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03028306482361942, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9238219540635788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39168540932620344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7108209450434351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19477662602167634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6706368548635091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04071927496720651, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04040117260334508, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5283737149329755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6077654277501146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6373741494612781, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03622962979530997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9691926662504617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.223893000955236, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4006484424427925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5554082067816899, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8211273095327829, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6819037494359084, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6729380795554705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2571115069901875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6042467750082476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15004656888621937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8624075147804908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6471977832240958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9509339035897337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8123911091790672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3103641909891319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18715754724114686, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4887144644290824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20821139406449585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5195289202927316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10715507327940532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38692981811338134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17674089127669457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4401324683278738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33609001691811713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9413911267532458, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8346764041559267, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8736329016367093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.553994375338092, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35797336655317746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3154889076190248, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8767229719691252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9106388653731674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2920335386357975, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9806809164605332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3379656082255009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15078181606645757, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8041460207732525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9568293614412038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3170449004517608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7880394840982945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3439798193464565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36002430711726063, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4605638026762531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5452253569538179, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4491409757535525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3149395518981648, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5523369261342845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09292889619120714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36982274838134654, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9679879771781121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1813511794606102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14155681656178642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3250487785586609, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4808656638448954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3691934492683169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.051899921294996876, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8031584057246464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3502573305904151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7812504439079886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5575792115197891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7996811794124956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7766885589795809, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6560946147932591, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7423262555539694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7531673779420291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.004188328430167587, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24671421720009445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7867925427150935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.56452689585484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2598650559268072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4071407953268913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7140763105122983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23236066120083132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16841087841899194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10264144188165991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2935726693070053, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41541877368386637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3266167519900929, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7133172844005027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0930544052837683, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7205342485250348, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7368293542148672, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9683506317544872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.016444372622031356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6241802259230065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.59732751706175, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25242246711246286, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25415204135371816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3755557122778439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5128561292546014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8895785014057171, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12178948185799743, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5803566957375268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24637648541255963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8193535668300638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6385212734718413, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12029672100251232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6851375677891651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3067972354218058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47219062759500363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.49436448029461144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7353652952220266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5520954569920917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7928245364601927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22090297237447487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40440983603375935, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7755775348469143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5084889654819538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3524136438694394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3489823401677048, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35657338742019995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41974029890783515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42820999041599683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.915668918173743, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35003393896214896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.539858151840436, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.00021308472086745134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7478184302270925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2968110074459833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30599757189463994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12242210286475141, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09862613523879693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3527875488450287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.732062923673386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8994529963083782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.883975388831173, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07279694635824874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02787303776998762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5349097499434774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.42443336350317096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7864837106762261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06881353980167582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8917072714553058, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8627575835249879, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4651712825486316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08299722076695759, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2549062028272755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12817836131046523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8267052484959563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7880335270984695, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7384330840865696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9517173028450858, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3593136027586934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8194411431992721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45605587295055794, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9172616451709099, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14654250138163172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20094863588748768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42183813029943473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7845670770749766, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6235001985694553, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4353506917028398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46386145101013354, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7153411216178591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7459543395891584, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.779526019625622, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8014141166442357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5512601410438533, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9446216244266377, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1030900702156814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29562589843591125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.599576288845115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5349513313927678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5463888420976493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2475898646510346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5682129921606653, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0019334373404489291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9026965610047311, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49912985873691174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7097368697867867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.757621651778692, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37393195603061913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1702207671103635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27170202977563007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4897969180680031, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28399000633537286, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06072255868948462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7079769942694749, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15620042842750714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.020048127486777645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8973933465587354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35148290800200277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20192566679459611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16988554282726565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07360426011758836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.057209630078897344, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3279693414673521, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1928740059266274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6472365688639135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2892798523918434, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5267745147612446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7269799027731827, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43817716420634567, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.692919265103799, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9082506925260754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.407950876415772, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3788674826932459, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.874056158838757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7938839252361793, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40060840658582264, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6692207173952565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6036766019619582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9818331004400214, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.427315738356846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8359576355045604, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11423235077790572, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3724048405786031, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.356305782149936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.44901814494993464, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9474974007158412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9953175907411964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3814965922140321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8281833906395688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.32320209642857445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9791918931630947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02193221721139227, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8331638806752513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3037987102617228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2273402342478401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35811647393158785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.85003315592679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02457078669114221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38281246917023815, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12177101200258034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2335531500198349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04161411026941697, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.784093692344956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12457402023456576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.995821685780742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16349712333147282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.018264330038826992, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9205030174673405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07700041072939623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8822304646231016, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5541173679466611, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6066337550916057, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11248230834001571, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08944118943405033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9636111490349388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29404405044500215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.227637782791571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9177640633641784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28597332310758206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7452046294489914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7562837242456695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6494590551948125, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29549006463444294, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4116890673218656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2832343707430043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11685188418108328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.283910624530481, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7452128055719582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4912229433765434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18320703927006998, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6106114777579359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3306474052850079, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40955019228306333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906660615393865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9460559616295963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7450705759692484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9744246387164905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8708910472793361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13472511131931242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.858401670335931, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04819377319311102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16551613410160715, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6250620738315786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7263077314120985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7873459757594234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5669740570912003, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3910030589611042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06159280574337922, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6235010990524448, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9716881564111965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8543205852790201, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5234077161159416, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.731375098786867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7035921323897181, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6370904007012996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06762474262377371, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.300522908423011, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4879329011269591, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.715936866398688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4240229859186311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3092427999880929, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5644628878018301, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39534462723734354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.010125516724901695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2861866476490693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.034763644798867066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2530384778581338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6522691456050769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.558617386125299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2066095754421966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5015348937977, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9815788694819394, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8121212622938896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6906225680300668, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41060256494826564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.025311157630332648, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14961642545065157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4207305235636465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7011953870275407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9368184740125074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08689785668756445, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02438401390553291, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13368890490229401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.032121735219855285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5441933899618077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4807070484828655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25285218605952187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11154413388298345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8557353819086737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.499412610972201, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3852606257152482, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4156941285552467, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8028837855709519, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7144969130336418, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18789120797660863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6598078999855965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39979968261008025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7219876135846122, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14624806895597908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6014574967822484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5658970076512793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8756207331049661, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.00763938485274962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03852904661313228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41367106680351085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8735428393998803, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2454562962002631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5288036353247056, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5883071527500081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22779984507057272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2267796328438061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.124776127545837, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5142997251763632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21861374216664142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4125784153605052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6374099958048298, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7272295947080116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32145850916079755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.711448676666596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9418577203384939, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42375552351546264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40726685214306046, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7238375628498668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2791775920071169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7292252605092333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07069678039629101, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6087549675603432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33431844828205537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8525089034797495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34620995839708346, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17997977198507842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13368157446459517, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2945440660710501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.890440312018216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6229966453772322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8336267623034694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31963714856169756, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6626728388433076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34338508389681177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6169126027884246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16619231797465206, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2993145739507368, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1315389965348719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5890783367841166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.44830459965080305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4341114441549345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11200378875956729, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.78673970244443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7151838769709729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9897649427601138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5132159560657312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2397597655078565, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7606224722636152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8501706084634175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9479877603449098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5168165155906719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3263156378900349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1917367456609722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5914601607576508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2638135731156419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28997151496405893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2643072113144227, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5682371672422262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21412887293393523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7272420069446255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20961384349857526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42802957544994524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27253507631480844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10470834715366428, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27716602226273834, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09571907171554916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3120180236354524, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43128211739451294, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7966294997089012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0026703415953885923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7929618173097095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30107687515844606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3436048743143336, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3695765040444883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07800851328293934, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4532107370415208, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5991966144232754, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6094623101813119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8310840385192537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8309064038057452, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8914398877628782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05284741715576757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1512151730874316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7579428864925593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44793283584124444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06970536828145457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7411168716668326, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10022407653112109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.722053221811338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41614404557057827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9722123599719732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8767157037329751, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3445371681409706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.045907919261239494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07089411022630987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.821265330352094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3551920034899445, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4605226502814572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5085951244158335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11935993125103717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9206823247655618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8141407301647012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03546694342567869, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10444944339066642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12163054201615764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6470333050827648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7575722881134743, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.873828354786476, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16705004303657112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6806326617561551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6504085320170865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2806874598505278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3207847613872068, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6102443427281394, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5279569431245121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.019117339004039335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4589492137863085, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11894255322351466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.998072624926271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.800727597642807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5683506904611386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6159489821882989, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7626661568588051, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.042323722105025885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7195525737993793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5291354810779918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8209168762009296, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.804483182778509, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13794594253958303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21747952013708916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4491862345717126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21786681028361432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.031510787685493646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9877634154668389, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21793011918418181, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4874075605608059, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051918755201009414, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.666164475612063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.024389050181578664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7966750983866229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7586465100477511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15813190793916143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.006548865049216257, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28875844460923816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.012400361859031372, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6586931628551178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.036043374042424636, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09989586291199748, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8981451815300407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.934698925037615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9848744420659472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.01068910389265132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20893696599984302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7983111657716031, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9644732918260639, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0366782429883461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18303831565244377, enabled: true}
species:
  - id: 0
    best_fitness: 2.6584240782091073
    last_improved: 46
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9806
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.04195004507194655, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8818074348195621, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.35030463551185265, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3403749810915415, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.11649655075618925, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4501012133121962, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5975161209265982, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5358420688531254, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6812104871660849, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7494571494094417, enabled: true}
champion:
  fitness: 2.6584240782091073
  generation: 46
  genome:
    id: 4694
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5802085026290849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3324160514349812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7149871113177515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7438226306534925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0668676829600503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2768070896739272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26279540512278454, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5778417206527033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9152518156471436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6867954943752088, enabled: true}
history:
  - [0, 2.558797384949664e-94, 2.5587973849496636e-96, 2.5459712521261805e-95, 0, 39, 1, 6, 10, 0]
  - [1, 0, 0, 0, 0, 100, 1, 6, 10, 0]
  - [2, 8.027165403332727e-33, 8.027165403332727e-35, 7.986928731892939e-34, 0, 226, 1, 6, 10, 0]
  - [3, 6.110871412763339e-22, 6.110871412763339e-24, 6.080240285473505e-23, 0, 396, 1, 6, 10, 0]
  - [4, 0, 0, 0, 0, 400, 1, 6, 10, 0]
  - [5, 6.130952270167801e-283, 6.130952270167801e-285, 0, 0, 588, 1, 6, 10, 0]
  - [6, 0, 0, 0, 0, 600, 1, 6, 10, 0]
  - [7, 0, 0, 0, 0, 700, 1, 6, 10, 0]
  - [8, 6.110871412748316e-22, 6.110871412748316e-24, 6.080240285458548e-23, 0, 845, 1, 6, 10, 0]
  - [9, 8.930021472991995e-84, 8.930021472991995e-86, 8.885259178719406e-85, 0, 925, 1, 6, 10, 0]
  - [10, 9.201735494660623e-53, 9.201735494660622e-55, 9.155611216765354e-54, 0, 1005, 1, 6, 10, 0]
  - [11, 2.3035127764275313e-21, 2.3035127764275313e-23, 2.291966273759986e-22, 0, 1132, 1, 6, 10, 0]
  - [12, 2.4994187291760446e-63, 2.499418729176045e-65, 2.48689023559916e-64, 0, 1258, 1, 6, 10, 0]
  - [13, 0, 0, 0, 0, 1300, 1, 6, 10, 0]
  - [14, 3.163450340575335e-68, 3.163450340575335e-70, 3.147593346783112e-69, 0, 1409, 1, 6, 10, 0]
  - [15, 6.396740884229933e-106, 6.3967408842299325e-108, 6.364676818235072e-107, 0, 1590, 1, 6, 10, 0]
  - [16, 0, 0, 0, 0, 1600, 1, 6, 10, 0]
  - [17, 1.0983401738613481e-182, 1.0983401738613481e-184, 0, 0, 1721, 1, 6, 10, 0]
  - [18, 0, 0, 0, 0, 1800, 1, 6, 10, 0]
  - [19, 1.649694661e-313, 1.649694663e-315, 0, 0, 1997, 1, 6, 10, 0]
  - [20, 0, 0, 0, 0, 2000, 1, 6, 10, 0]
  - [21, 2.709730369018479e-240, 2.7097303690184788e-242, 0, 0, 2106, 1, 6, 10, 0]
  - [22, 0, 0, 0, 0, 2200, 1, 6, 10, 0]
  - [23, 2.93514215182369e-175, 2.93514215182369e-177, 0, 0, 2367, 1, 6, 10, 0]
  - [24, 0, 0, 0, 0, 2400, 1, 6, 10, 0]
  - [25, 9.448525102603307e-35, 9.448525102603307e-37, 9.401163776276839e-36, 0, 2554, 1, 6, 10, 0]
  - [26, 1.2678464158777715e-200, 1.2678464158777715e-202, 0, 0, 2690, 1, 6, 10, 0]
  - [27, 0, 0, 0, 0, 2700, 1, 6, 10, 0]
  - [28, 3.5672288771820803e-85, 3.5672288771820814e-87, 3.549347918080128e-86, 0, 2857, 1, 6, 10, 0]
  - [29, 1.0029261025520019e-100, 1.0029261025520019e-102, 9.978988723855477e-102, 0, 2986, 1, 6, 10, 0]
  - [30, 3.6899284283246e-311, 3.68992842835e-313, 0, 0, 3026, 1, 6, 10, 0]
  - [31, 7.906098174419041e-259, 7.90609817441904e-261, 0, 0, 3105, 1, 6, 10, 0]
  - [32, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492533e-05, 0, 3228, 1, 6, 10, 0]
  - [33, 0, 0, 0, 0, 3300, 1, 6, 10, 0]
  - [34, 0, 0, 0, 0, 3400, 1, 6, 10, 0]
  - [35, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233519e-34, 0, 3568, 1, 6, 10, 0]
  - [36, 8.488933827391476e-201, 8.488933827391475e-203, 0, 0, 3628, 1, 6, 10, 0]
  - [37, 7.331400616182085e-105, 7.331400616182085e-107, 7.294651509496912e-106, 0, 3764, 1, 6, 10, 0]
  - [38, 1.0162007528166402e-128, 1.0162007528166401e-130, 1.0111069826308463e-129, 0, 3889, 1, 6, 10, 0]
  - [39, 0, 0, 0, 0, 3900, 1, 6, 10, 0]
  - [40, 0.0022555467553589167, 2.2555467553589168e-05, 0.0002244240685388716, 0, 4019, 1, 6, 10, 0]
  - [41, 2.4994187291760446e-63, 2.4994187291760452e-65, 2.486890235599158e-64, 0, 4189, 1, 6, 10, 0]
  - [42, 0, 0, 0, 0, 4200, 1, 6, 10, 0]
  - [43, 0, 0, 0, 0, 4300, 1, 6, 10, 0]
  - [44, 1.862743774012543e-164, 1.862743774012543e-166, 0, 0, 4481, 1, 6, 10, 0]
  - [45, 7.581701149200623e-163, 7.581701149200623e-165, 0, 0, 4515, 1, 6, 10, 0]
  - [46, 2.6584240782091073, 0.026584240782091074, 0.26450985603198085, 0, 4694, 1, 6, 10, 0]
  - [47, 9.519371262225895e-294, 9.519371262225895e-296, 0, 0, 4778, 1, 6, 10, 0]
  - [48, 1.4058861166433316e-154, 1.4058861166433316e-156, 1.3988390240627329e-155, 0, 4897, 1, 6, 10, 0]
  - [49, 6.295812674013568e-238, 6.295812674013567e-240, 0, 0, 4962, 1, 6, 10, 0]
  - [50, 1.6797427142190966e-19, 1.6797427142190966e-21, 1.6713228982193756e-20, 0, 5053, 1, 6, 10, 0]
  - [51, 1.564791258531141e-238, 1.564791258531141e-240, 0, 0, 5163, 1, 6, 10, 0]
  - [52, 1.9260875074706627e-244, 1.9260875074706626e-246, 0, 0, 5232, 1, 6, 10, 0]
  - [53, 1.2556157205792473e-118, 1.2556157205792472e-120, 1.2493218678099268e-119, 0, 5352, 1, 6, 10, 0]
  - [54, 8.451782167617943e-89, 8.451782167617942e-91, 8.409417077941611e-90, 0, 5495, 1, 6, 10, 0]
  - [55, 5.023071208259318e-155, 5.023074052770405e-157, 4.997892719322555e-156, 0, 5549, 1, 6, 10, 0]
  - [56, 2.6207852121615946e-85, 2.6207852121615948e-87, 2.6076483614555918e-86, 0, 5654, 1, 6, 10, 0]
  - [57, 1.3540082812913828e-95, 1.3540082812913828e-97, 1.3472212296232527e-96, 0, 5775, 1, 6, 10, 0]
  - [58, 6.130952270167801e-283, 6.130952270167801e-285, 0, 0, 5851, 1, 6, 10, 0]
  - [59, 4.710762391466365e-172, 4.710762391466365e-174, 0, 0, 5996, 1, 6, 10, 0]
  - [60, 0, 0, 0, 0, 6000, 1, 6, 10, 0]
  - [61, 2.148967799809217e-281, 2.148967799809217e-283, 0, 0, 6100, 1, 6, 10, 0]
  - [62, 0, 0, 0, 0, 6200, 1, 6, 10, 0]
  - [63, 9.03328030755555e-28, 9.033280307555551e-30, 8.988000421880398e-29, 0, 6399, 1, 6, 10, 0]
  - [64, 2.98041068387675e-40, 2.98041068387675e-42, 2.965471187875713e-41, 0, 6413, 1, 6, 10, 0]
  - [65, 0, 0, 0, 0, 6500, 1, 6, 10, 0]
  - [66, 0, 0, 0, 0, 6600, 1, 6, 10, 0]
  - [67, 3.751082087958496e-59, 3.751082087958496e-61, 3.7322795530743796e-60, 0, 6724, 1, 6, 10, 0]
  - [68, 6.562914584252396e-153, 6.562914584252396e-155, 6.530017562134951e-154, 0, 6889, 1, 6, 10, 0]
  - [69, 7.622943167354098e-102, 7.622943167354098e-104, 7.584732685295074e-103, 0, 6997, 1, 6, 10, 0]
  - [70, 0, 0, 0, 0, 7000, 1, 6, 10, 0]
  - [71, 3.4486244264355596e-77, 3.4486244264355596e-79, 3.4313379796024e-78, 0, 7144, 1, 6, 10, 0]
  - [72, 0, 0, 0, 0, 7200, 1, 6, 10, 0]
  - [73, 1.9733281334438485e-80, 1.9733281334438485e-82, 1.9634367020656897e-81, 0, 7326, 1, 6, 10, 0]
  - [74, 6.130952270167801e-283, 6.130952270167801e-285, 0, 0, 7481, 1, 6, 10, 0]
  - [75, 3.846662119304575e-234, 3.846662119304575e-236, 0, 0, 7544, 1, 6, 10, 0]
  - [76, 1.4903488901896176e-240, 1.4903488901896176e-242, 0, 0, 7635, 1, 6, 10, 0]
  - [77, 0, 0, 0, 0, 7700, 1, 6, 10, 0]
  - [78, 0, 0, 0, 0, 7800, 1, 6, 10, 0]
  - [79, 4.493980052979529e-153, 4.493980052979529e-155, 4.471453695322369e-154, 0, 7938, 1, 6, 10, 0]
  - [80, 0, 0, 0, 0, 8000, 1, 6, 10, 0]
  - [81, 3.869707366253283e-94, 3.869707366253283e-96, 3.8503102147009676e-95, 0, 8155, 1, 6, 10, 0]
  - [82, 0, 0, 0, 0, 8200, 1, 6, 10, 0]
  - [83, 1.1914033594857642e-85, 1.1914033594857643e-87, 1.185431375214958e-86, 0, 8371, 1, 6, 10, 0]
  - [84, 0, 0, 0, 0, 8400, 1, 6, 10, 0]
  - [85, 0, 0, 0, 0, 8500, 1, 6, 10, 0]
  - [86, 2e-322, 0, 0, 0, 8624, 1, 6, 10, 0]
  - [87, 1.5909869822772937e-13, 1.5909869822772937e-15, 1.58301205996608e-14, 0, 8799, 1, 6, 10, 0]
  - [88, 1.8650005170758436e-91, 1.8650005170758435e-93, 1.8556520846878126e-92, 0, 8811, 1, 6, 10, 0]
  - [89, 2.2536917402704392e-153, 2.2536917402704392e-155, 2.2423949686800432e-154, 0, 8938, 1, 6, 10, 0]
  - [90, 2.9761098323266005e-80, 2.9761098323266007e-82, 2.961191894614461e-81, 0, 9057, 1, 6, 10, 0]
  - [91, 4.1108319250881236e-43, 4.1108319250881234e-45, 4.0902261215195057e-44, 0, 9176, 1, 6, 10, 0]
  - [92, 1.8710063495810744e-82, 1.8710063495810745e-84, 1.8616278125798864e-83, 0, 9284, 1, 6, 10, 0]
  - [93, 1.2155198666856294e-187, 1.2155198666856295e-189, 0, 0, 9395, 1, 6, 10, 0]
  - [94, 3.9122169332089954e-195, 3.9122169332089955e-197, 0, 0, 9403, 1, 6, 10, 0]
  - [95, 3.038296150708851e-73, 3.038296150708851e-75, 3.0230665001647165e-74, 0, 9513, 1, 6, 10, 0]
  - [96, 1.4670892651894382e-254, 1.467089265189438e-256, 0, 0, 9650, 1, 6, 10, 0]
  - [97, 2.593669466275363e-270, 2.593669466275363e-272, 0, 0, 9718, 1, 6, 10, 0]
  - [98, 4.1295101740356703e-81, 4.129510174035671e-83, 4.108810744569462e-82, 0, 9831, 1, 6, 10, 0]
# checksum fnv1a64 8afd5b78364e7076
