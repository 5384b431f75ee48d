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

rng: 14031660419606336031 4849971172106981932 16001182659713356342 17395571577818826510 16923926186912938988 999983645485865895 2320338520404304150 6503750671561856002 11982306540934435186 7379225959729219380 9127931297437798533 8933273936672241051 5221517112110184915 9703975551508912356 10142325649514790746 6858537448609403363 18111184716262655429 11546948855231385049 16236290610942836441 9995929263604272011 10810096416285121409 11771288015400778441 1683452474975132683 3670065400138222062 18305164131575136770 17934275692058735793 12177888621301821839 17752881661790856798 1900022474848352216 7276229798725717224 3638667698974344903 8949170919367352835 5864330087511655875 10765633056761910860 5408831795270117876 12687476595120486288 17012093411377863563 12607659327222188410 16135886715120325708 16370356967838531281 2049507720075778878 12440033401181933143 1332062791240271972 15623830042850478885 17032875039944415266 8996316239494815289 1174724795399068777 15000198553835568713 12353934183032484661 18365487354509250714 9097614146532209521 16706731577945334325 9186343510941940079 17203514791751697594 14275970516854475329 13100875355340585975 11184633900872879871 16668796314021278797 7782139998510430342 7979576905435509485 13423107419405617921 13232858444898818820 8049957460346460077 15892245237135038960 4449882075025171621 6567822987564189009 6027724858675053760 8206917676041916414 3036720074342071470 13929092625595460871 4821714534876407224 10839893499194130711 12811249665846165869 15989619950672726514 13336512325149807031 12583462682180745559 7865028088605246846 11783331729022427287 2254664305929080592 13038185258311657648 4446751049056016190 7368552695895098294 10675572701123357847 12940188553553916628 5571430195719977225 12520688352493562755 16121725590634568729 9547608655985638349 5468914622110594115 17323960814821703066 16792457828473837850 15494029310222108836 1551934073165546667 5204572327295321069 17513762616302648397 6598907052942148459 6357944013413335697 10514291344709882472 13427663183633133195 752877976745870234 3385539777011249756 210253858012730840 17305827769903781312 13989359561679871172 15786222997842755186 10994051215312211619 2913190150029430123 1996644112604045107 4456686838754273165 16601486261552163372 7695988922634522038 13462291610567432287 16916690540185577917 10580333962659718382 14935591406185428097 142857598153338285 13662982740277605924 5769615343292781216 8556248142772786014 15499248922733449823 8926168592684506268 8977530757574577882 8765491513833395875 17446612295871136022 13000158466032663194 3305824711199564508 13651957779536071446 9276068815876799433 2759009164495345672 9166336352542629089 6178214447281728827 15889554290680337272 10228648058164183737 599900345815605653 13460963812702307390 3991839298517091686 11000768860249551906 10656008251874153970 12356425999274098409 11973584031913782066 16487828177199207222 8523380892705102849 10451598648216032207 3908276942889088719 1324844208079191865 14673461573085582721 7714221391645547063 17142758672084545132 6992922123326329567 5255533697861574884 16734490595827674325 9308236117079202068 11427149470566632029 272276118970706915 2668389338554438642 1915516502727586844 17193506458611436815 12266498108765794759 14119583871167508581 8426576333343386527 13559210542722297477 9787943184862836743 11523753645462211091 13796606425167161403 6072354647226177212 14673229144724239966 6495508647193049772 17541225965032716432 8517295808568963874 1233930970648352152 8024428497404812460 11171050432537689219 13482518495998491475 8829222764280712918 1906265597436287433 11945589236107756940 2242686795367116564 8441290747607432079 7228870828013474878 13971580562231275296 5234161565848098250 17878464678442067071 3919897698216657245 6472296568728858582 15341837137035085244 16714020523334999436 6474066310925081163 5120514634160011706 5435444357741816904 11264842331447578912 13547547205298565654 9307250086155268556 13928214746519332960 12465762116828272538 5177979451641477779 16003792800451318107 16612664233408481395 1308696122648621462 3578550324750354247 13539125091720856811 12271414593542636074 16025204495221587522 1055324287853301217 714720781071908688 4204067374366296548 9250394265004833949 6479664914911800783 17255965900712804276 422770840370089459 6597728907068173108 1957225603352680004 13142782135710144425 10295495854866536299 2769725996861339180 10232109792894308747 6539756866474319266 15947032318905048420 5492432364224036965 12878469280555743216 12982913725966374928 17375114363266107106 12099406443221680056 355349514354191676 9825110274696922361 14712667654262867432 12061263659114633250 14014197774436622404 12836273081530420975 9606125316940410695 420134499108562179 15787714016921582533 17596669170177654352 9869530497343427012 2202633296022249301 12392748456001209599 6759165818216547371 18280806695633626456 3061748351471826686 9267005974730922337 14340344558289128807 6196893192139432415 13795260678245786395 13860380441010730783 11004887352524089031 8072807708509236600 7895052162842448777 4606786563752383705 1326536689057003517 15468939629295440740 13066231189458139027 13800048408419823308 13328902626353719536 5101887010484281541 12116473703257933899 17448736266654258551 7032012101332368737 4364127884950382603 17514729573289800765 4017380275348612915 6062828212725200488 6845713239278653514 13364771940059290566 10655322505840186015 298491736949960934 1896160392074569880 4568423216046654517 6688327447598100854 5406662808755805130 12593015939899616878 11117737692212224970 11557280544938093650 119073850051038421 5452355424984912958 1956323284092843409 13577977924482552273 13008725701991276330 9141265909041507050 1043190232361254567 4077429371970090698 10354204353901354717 12618449457145607034 1298124361615093940 47524420015588282 6916116740211903221 16024002894818006780 8034395348943003429 16767901030658131684 11589742831744973538 17224636260753943147 6413107440944830735 2567846587432197743 7870298308873855653 1710696970519891197 9567538015627166148 8471922604500889769 10596435671850998104 16279288542747011158 5786743211543223128 12465044544032590565 13421762827939056060 10141969751542670103 4435935688093374002 16719359013957372946 2643882093909206599 5878381854680126904 11856560045177113832 5947765685485735521 17988079930394782695 693408688775759774 10699586311276623265 10086054835963109320 13001088930586182906 124
next_genome_id: 10000
next_species_id: 83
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6600914465970884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6669758806547175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4586864436121112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0522665193036016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.628219126475809, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27658518179223734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.013545277192670957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6982069187129156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5416959670481636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33023499164221426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47838242978057854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7324564285181911, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14204542119078845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16154408132804488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5889557264544061, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7437055007832114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5489382904363935, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3146310973676474, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8751755223195592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8261502322532168, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7673475152949829, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.456650636519059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14680733570807614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5245422975694658, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9823674191058713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7875048823181972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.046503083035397186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24638806944077363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3346799252753656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22584049437715104, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2756614380856943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2603936593208993, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17195288603400893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4389201440224797, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1423260742233341, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7948179478730848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41318769831225266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9292606072813405, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8915680894979441, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8367272077942447, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.340358532929562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7195784554072631, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6025561253646488, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9978367160218113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3829935295811484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46537165552883875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6120797124216375, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26885115902665624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9700594700990068, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03939389729536247, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4746612842323854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7188965097312101, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0641004428330112, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46030290924670303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41021929121066925, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5085201998371733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2051391781560865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4385803166193576, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.86101550884421, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24852347178549983, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.019863254600212876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12667266671501154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8673335633153731, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5404824995821742, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1392228105681581, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3028450632053217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41982553128026745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6167717911771347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18925952206071273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7142730284827192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.520167735699756, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6450299201519121, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.001212590351230558, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5287408440033741, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20302436365167287, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5719175490795112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3857944803072859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.28928768488275325, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9918653716363628, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21704039065098657, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.42800271541413215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10976875701976962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7464840459368933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9155008620097627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7913068294197665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2687611338155671, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8274003001987977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8592911196338684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24995400159143366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22164366669752722, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2131288787009138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47672761520560014, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31393573101044003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6396291857358705, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7960205769411519, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2778275900449374, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6470106403015727, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9785736294213878, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.540820313535481, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8260269396762538, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5572669413330342, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6120254458986247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2521906896494315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15920367097074495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.638116898748561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3393648279215453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6011731760091219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2976916355961361, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18689153504467404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35796516417825375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1915552721864806, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48881733934091653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16861738564506545, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.47095957645789555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3502655078338546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.35677548813978754, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6360289947045561, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8017660223160663, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3221450890077533, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16352830483155012, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.22707079913830075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6160200919883829, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45855041397462504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3014561491701353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9478524224446463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13823346458072638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3409323366623098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3196032570578389, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5257469969230537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4615888762360647, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9974378454039039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5781140767974542, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30646982415479984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5123729701490505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3746484137390689, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6859886370661852, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7600728637721657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8601617838811597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8539569063801995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7698441965390457, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.3235475981259395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2669446961124968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8274296910128027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3098634393822377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7876643234694527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4913616624522592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1268687905714143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40802720238708035, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04756676939850735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.930217984635537, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3921149426409738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1987998067786716, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10116483252193098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9253122413193922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0492662749090822, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9441696799241202, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4626223980327522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37932407260378787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7027852411166313, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8745100248453945, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7690973502393488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24387257252096228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29201884179932547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14575257613287196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6527190212433118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8622544909431813, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.710772134492702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47954404520734406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5405802354090667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7624131516741677, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09065895726380924, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9344476915078026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21308752549010035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7166939438941948, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19512537716237577, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08479018964420804, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0959851791919013, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3981743708359482, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5932953061778243, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4702861027097369, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.35133056869035273, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18078041685812818, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8973604671399633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8656162970302774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9767626143562391, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24623705944684637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6364611565220608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3848766111404214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9223341844259203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7353683471701644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8907246729824301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.45989546919118984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8214526424270712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.29483595055154077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9592721654393686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25411329042825526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5688609504098976, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3475048016169111, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7405224831094781, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8576222465674321, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4569771034889216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8586241124050535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4619037151918983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8668921636026083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9594313264983119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19636149378533196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49108676693094244, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23409054909542015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9800391483605146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46625711346509147, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.33218304936290743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5788085982341251, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32422473926966444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5490593083943853, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08902463338428457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4645795941472577, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6103305699274777, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3703151497996402, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29686034042596376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0006915087246870399, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.3798163683729381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.839469257745612, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.905646752040004, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0885804517164217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9021480973967515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7579345460894202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0004017434468823744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8827419814625732, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19918121707946224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9900496903312848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5852161085353957, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.886676301063952, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8792993813643224, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5188121460622301, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2166808403311402, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05994893259229528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31522020414723073, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49367086813494176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6449717733051064, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2530033272804426, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.39540255619490083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09222075251820083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19358015853893407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2597177161321922, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.44727195797257413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3323225412643933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6596666346571838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8361247087584112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15691409354168973, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6058318084084104, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9376351832283589, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40393820001079783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13247980652778968, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8356132204033075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.25087635007489895, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5915110431371764, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03091233115195058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.533807642018842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8359977150097819, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16111169787121837, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.15961938331807102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6100166532151421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14281002312919888, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9587397852066841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13087644563204148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7152556848548564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5051589201563444, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15130645129228104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1415945461588799, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7857768626377608, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1132852661371293, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9018546513454775, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7264868095991837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40331634710357234, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.946778955771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38877010220027164, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5440727400587084, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07295949782309785, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2441614561235561, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2825212618129922, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9574132459517675, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7900136375914628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4537918998806274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.37305253623025236, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.800668766016138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7547742109028353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7139440591190191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10569294920414318, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7881616797478628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.766132687363517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5266219382738677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31024976034279117, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.28284728775848067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6622148724921104, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.33334748889784915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5519157713238565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7353969286215238, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6542985102589116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8324169815697791, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6904552751798614, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6021397192292035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06498573492861404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6455328781629881, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9491727928079756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.972774088486551, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3247802081583271, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3492978864063616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5177417496353496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5749425090804017, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3332538921847479, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43100867732459336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0497883642619823, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.04460244299244809, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.529168619900509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.25275852465570803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5415024489067111, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10942799858317986, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38639924371342826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9596918805513803, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20291165728760174, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6726154921627787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6239650719140086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15845970342150562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.42186574059804083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9644845319291, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02586298910028262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5674619702961718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46054747680456853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3617029987599991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8235324943393345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33655772715723864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9166863332095552, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6348463865038663, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46604088064214766, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9662703914964863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12654185260046957, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39699814480975837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.013165686378613595, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2428617489137801, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8827303652591192, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6876374771418106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.009424404649585272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2792153342337227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20837217221352766, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8499940093952605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2754940785527422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.024834418640714118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4710137756953132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7173780505015124, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6196230547600945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45908127892768147, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12800948594297412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.816105653406928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9604424300893772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8721798213977432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7371634721435452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4624898451446755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0626647819450501, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9344575689926953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6670024389961373, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.026481656344130133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5960205461019101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15559440714665262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3790049883142743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2760191648876835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8369159942388276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4154017249356874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.32478008997737606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29406417982333943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.78132846903606, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7637077331120836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1614398229117684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1998351151421125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12538191515601294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5929716617873595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4491886585477862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8092886436824485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29162718317460956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6086409220261282, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6298148723647452, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.07299488362912165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10060745237194713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8431689288721944, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2852091426947416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8879057028232529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6454723048079438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29145209954432394, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.350864202089187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9168640218248196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14509048517412548, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6012501786950215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41587350941351153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.80848332708311, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15517789367412504, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39805185468328963, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7871176701865543, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2366786029938137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7581372624860145, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12886494837140394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43721064582453195, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.16278840243244175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8434493873034383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04668985900367817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46824442876480576, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35178907377234814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5660903616752007, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5177020712691787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2521258343850705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9427400511884736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5320385347828427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18589647918905272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.471435219133582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.007914758416709633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9666266068508771, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06038455605368842, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8333000635717822, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1262100194904172, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08286424074718846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9795891947977957, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3174275717016144, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.06888873065007517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03013908457126524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.011900458804605885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9711408154870573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33201238905013586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37753882023098106, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5948717303862876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5997523435034371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6976358252598562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7909082509289023, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9023099098592746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5237947656274771, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.29879091755359855, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4019947090790532, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.576162788490632, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2453992338188511, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6026562158007827, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23183695243804658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8868793291317878, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9892386197968832, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4598243563528064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8897545622946834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7193334136910572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40473625968106863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6265259539948196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14384754804708022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37644026776881967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5933798290580532, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7267484063381895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9436236195005887, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6488717830226909, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.30840784199883564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9628924941372039, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6975532246393208, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.640900981768133, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8170772272137112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10886463055099527, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16152495158827196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9427028333306677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.00027990805232880334, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9540048464920317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23099146628852352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3171830879617328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8711571198727643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.820192123686293, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.571540926757895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.398030234078109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5947657244770921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9317109094592946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4492912033869201, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7132029864187321, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9763594838429528, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5109042120785889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12940024659958804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6732290205173805, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17196684087861325, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2781981443383983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4079207831244609, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8457400543302722, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12114971187259038, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.04354152491483787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2900520782153848, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4499433974726823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6615966245484268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8486804025320807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8329994757273558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9868685143107423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4518599310069207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.03475779849662319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7809797510954324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.491559693787496, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.563037644836694, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6728613803977601, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5275060820042952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6912844775279123, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8966013768609615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.869339328453004, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5102103882530515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4990250667250744, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.054788444326528074, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6448831297129669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21786433105062053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12007648496998757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.667590839865613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8132428208271607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7838951703465056, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26383264775185356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5964736367789043, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7809030570550708, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1275896639884866, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7016464390544317, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08584221504119594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6093392477564663, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.13814221482163425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.004530055529361698, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9164758319769604, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5551819383891519, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4381943936240662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.633986856850498, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.47438602581644873, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7614426482319865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49986110641457504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2094313881617269, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5380008311782822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.32188691235837763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5555772272714246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19169002809614089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2627401138323062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11282346722510228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16806120714574968, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.32993435156498885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12984844915619687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.043303577310154884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2810355650239631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5923331050408818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7690654259270209, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3045068001501936, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.28589322462893096, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11751862580707906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.830448145932015, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8186685720350515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32062005045430486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18748044141648168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2030129088753423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9854432433400266, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8994281095160019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06336581330809832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.840421742973825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5378594149932261, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5543517632998405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8934517998065914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.47986374766840023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7538802003398297, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.22437970409635377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2523463496910925, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09717465310034257, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27400317965635335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7646936821651624, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5844957373606401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.47240700030863025, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9903992887515771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7184125428339683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08946559835750345, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6934695971051232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7037157522739608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8604324808723398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13508696724156555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8782633701604661, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8598361787439295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4907014328997936, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5949182043690104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.572271177680983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4774362930635567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5044569467548043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09812524830025571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09367963070041885, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21683888462643797, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9461274796874901, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19354320500057254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.38065984875995995, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8093533835081468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7260904340336414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.660257350338479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4178047607620299, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6722611666686908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3849795989270599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5417253147724497, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.58960012736224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7649990953661663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8643221580095437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7599924194423904, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6250750669446332, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9071840773207385, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10453714947400683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24694712588278045, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7011047398139438, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2797759010038767, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.29576567471049575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5335898618914439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7521322070071601, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.25959190521069875, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.28967750125365566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42422820894312174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1652816592905959, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2994550267026097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7381493512175736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3266375510134729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5412583477088233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8350420268785455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17402164443818924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9271571169766775, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5753653580992366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03635816187966534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4129797938687103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.045546218678933714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6047695531008337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6522995339387321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2557737651450336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.36918709191810595, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9023977868116586, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4049318571035667, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25256701297086015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9706066019838677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5345819859136369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46200963641280546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09569038639651284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16276501136550414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2815544640493053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9255800708041668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3386862942865745, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3443819646216937, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4721193010925486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8628902553543303, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2467331281779921, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20308782578399143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9283066532506841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09554172661247695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8403839071672021, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.21367915243917324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5702843948915168, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8233163593118282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4212628113104657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6609630902169852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8690483560601823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.596882020600211, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7008193163210799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.846898503820561, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1120050487232076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23893443743933562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8263762326151274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07283105329873507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5134526790044023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6758292443662497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0008129244506849265, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14635406591801847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4003541332941509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7860950070574941, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0467146436599275, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3764721930449013, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3528029837158313, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7468498204831071, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.018905854593664007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2810312006972331, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36991478277491474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13642817144564123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7145083512261539, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35002248784864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5912171207120152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3458579313209129, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16073349580937357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.016818520845829132, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5782265968472804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8284348261552543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7038139557529002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5198884281277341, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.02203606773526179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5744868049148981, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6348467171708085, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1517601074884627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6880770212497276, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6289605998251326, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6883413308086317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9766975466580861, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3294338475891294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1274707226269951, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6711224066982675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6970182724196101, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7817795522649422, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8221972033136513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25654613532532644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8646577675548643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8323014878806707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5231203910950044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2508050091347527, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7111148928131554, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37987962016956134, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6535355373525824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3411390305282085, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8047275357104462, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9856334357098913, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4475554995739657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2627596799595846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5125510750597504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7880310040709557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6113689099271511, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15376467900312707, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7148018817957191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8102947826884923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7772521609909213, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8025044384358164, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2883080909136462, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7534471737205921, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17588188827939422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7344144642493362, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8074196966930496, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27093551916445535, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17530001079192203, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2729892908223126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41621280653058057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5134902300022355, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.95020940125382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6719279843883779, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.348676129414939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8415304082582582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20515413668346838, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9431762590713522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20385918146091897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08413840404272421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.185094810553468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8362398725703841, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9304028023834674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.28703743058432285, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09556821793917614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16908900795621462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19828501188411352, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2292329385270513, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4518388894541563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7559297663997802, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.01404662426599601, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6195008896140946, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.01361070257012642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09055081300980206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7154612521806962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26186954964506226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35490850047128775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8223163837871903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37525506459639457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2561923777510746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5358453141274102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5705817583216677, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7184256586184461, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32826655221199297, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5884223251450824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.977253067401499, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7537931558009403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8908441630789008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1631129935167197, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12573212145854296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6896007270877165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8100367532635411, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.2138048268156305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1519978537985862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0724419257563127, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.867768032871783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08642258763835664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.006664462076591882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9247259816647242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6970942434704184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.611108605989181, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1535498964974693, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18700111061502955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11735817930908654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8615730997336422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4037889402519148, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.280526272167382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8827329770358783, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.46283773337451106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9765268447804238, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7576159674538738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5992247242005084, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8198048890868919, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6679949390483617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.885004062617528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5276648289333845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7159948612742675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8536283494523909, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0011729486076910156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21163322024833797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.375844038948435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.694770733115541, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6557313078237528, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4100382282474886, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.035695821199488886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08909833519700472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9854664248765364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8058036932422823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4432824973131604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5808210194275953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9464308941501784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02516991155647741, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.34261599097222484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4775961678638052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8346803125451663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7210911210908018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48713525567291405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08333791836525162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9429724203611363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07728498392354632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3687415317325087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7597342226746227, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8095359479088255, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6442460611045335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.464742161740082, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6780690969677143, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04865036549316071, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.001993029607138208, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9747393929328303, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6010844583302901, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9492805997919809, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8923354918485871, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7698961208226556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7286805692157958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9890121366702913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47844179314773516, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9212811762628013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2520953269626398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9461362819190171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16772403973085726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2144063458946912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3955746099554778, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5401770213889501, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.025185321216958823, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47161108540647767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5898134133907666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8104768511346461, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6413358460064797, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9910239458755012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.78445725382978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.892548444042867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7358978256924551, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9218251702309188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6795792508384304, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8901626149151902, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3803313534871777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8428468335883401, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5646866467046012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16276265581506433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6974093623919817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.792625368170075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5134936181593959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.051779571639083644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7920586318814327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.696540440238254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6481620794326715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2992732433719758, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7664556296685576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03539133002262518, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47384495944808, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7374015380182779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3879381417019112, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.10116552927468803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18462660294144628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07850986731893017, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6015073925768624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31476074839298596, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38170060784158144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4052417203102896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04446391434482311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9958952233120024, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36895803080562795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.83440264337806, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.19634381455190164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3520539553206812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.061068102647051425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5306492822221338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8977711576344103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12523026546440175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5878811189328843, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7749810867083198, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6309184445827178, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.14473400466880215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16771122770439373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7795394494070769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0725241434329309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7729129709613809, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5749516763599853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6564797342502631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31112841865310137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30659896289926203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7602745398445108, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2726508148902749, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19615582347062488, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8228679701894315, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.410131259871803, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8717470836961623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7584620658771439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41962396542008507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09970642231192062, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.05708123289514333, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.047263020545287304, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9282080296785253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12853627973637827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5284064772120027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5345005177871405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.920379429265725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5228337884995387, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6822579917601068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8267351236487339, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5643320438240818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9495149341893501, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7879686837323641, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7496788600079034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.29494191059123653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.044215709509482615, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7185845082162376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.025706849819346234, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5528234361552409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.061037569580049134, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07253688599814545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7114601529735529, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.34624528723389925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7815682052484656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6876991225698237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.42138537363980055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7501293894421346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04213272475286267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8107036267435084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8422451027686173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6744510908762433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21223067087986514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5679320072719041, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8295576946629886, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36585310967460205, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6374054407907956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4871112928033152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6011557097506581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4097088141244747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47797455873090633, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.013639828243426466, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9781245659322289, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.09819416280495408, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2400551759537457, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8601064364938578, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41396190433201974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8054235293113174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5168044712731898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6059980793630224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4673259294947709, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26534297221940695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7790744259584097, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5847529790153094, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4885576798121509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.39248140798029296, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1570716230064333, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07733388674694464, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5252645819038391, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4983653992967487, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42807228849904777, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.348526163541496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2898288035711414, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.22050707210853449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2804082669388541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3353989857977917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9727968034898877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8183748377530877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6859245853017135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10533965257910327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4628442661217027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9193245825316998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.243065128585209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04423356841069248, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3414017917828083, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17071875950929472, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2718332657994802, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7337835409082936, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.475006599054586, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9745905386253695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07417181959499675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9774839793055803, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3642951527029228, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.3309052678039943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9957868036252036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4018978816854586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.753774937852711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30867752751539745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3842900591001561, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9932084873137281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8769481600324633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9090828148866776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8295105607404942, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8172922333249617, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9785188572531562, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5123576484450938, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4481306811648611, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9706966498913436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14668314816467465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7065783916948354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5866450518984505, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9594607322474917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7105021120713058, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.981856360173808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.511262849414964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7767700827216539, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14479477390234696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23196286814136657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7769709104510172, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49742297741542685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2874183197174689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7521010909487031, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9985512345761278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28539004914514154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8257560926057099, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.010335786275114556, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1479061186172348, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4892118731381725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9000529277952376, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.42409207514608815, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4294321334385194, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6526671727263333, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7651001921207339, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4661007594118116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7300988376943254, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.760654826796872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7562188672159043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8955993876035018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.00883678512983943, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2773342329864399, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8552918775408858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.454158899224528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35585814745845656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7267543728378563, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21345481901596597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6859234328756219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5370598398399427, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4501281471419638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2683656446445397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7822312405992806, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.30689760306496217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9276882043021115, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9430592693781745, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5994021630276387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.035041652691321756, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8191867540286755, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1498070448082569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9276593325909543, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21927949316038498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0066425339015756535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.027915616921078357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5848744171583524, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23691255269782663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8859966907856991, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6728943267363405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10797200280655428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9911135651203915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7064492874696837, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6546629253827998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3513866831769945, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47056819068017997, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3595997080330835, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.975733927468845, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.2681251698331313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10558666954622753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9930272494205974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2281023940576541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.009989732319324762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8211636295719953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3533379612946692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05142975119711157, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.019518589384007523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08103917754014955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22036210295749514, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0067220145645112694, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.39268090711260006, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.113511824302587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4175021706026172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5750976338883604, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4302167343271137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17392729201894008, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2801662948419117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32742113880067714, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.3493265891914896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5466190718945767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5961951116523125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6951969685367008, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9474925590053898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0980280190418612, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04387620577472595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14181226527685675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9925078642940282, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6606788496932576, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.48970548820192583, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16063747134426287, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9814789005658824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.771329325723163, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6647909696479177, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5708771440786864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7219960556658698, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29233594571813515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9218821250252418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6976150505690195, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5977936374570492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.51315363855271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.639005627466773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36680903419904776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.810812770408033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46503340036530916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42140691794960117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18758704508523283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8016921105195514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9927596494464404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7059967274908094, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.02654829342773013, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3532401996810255, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7237971054090124, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6428538464544371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4178325269838976, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1644200626520982, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3529183093213486, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7824763794524878, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6240544792775682, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5395244634985792, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7795401046658474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19343531129036529, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.378090299497543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5951129789067482, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31610332561714816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6228071946519724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.537563182803865, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8617834102143704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8946903515806564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2923594282945827, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7971049243988197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.43222527524518073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9277877794055192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7783294580088373, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.048185524667058166, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4748573869512145, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6141541772506702, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.49927488796461295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.771662995997042, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.23543535940287708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.45838286990832255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22761089961409042, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17805192677762594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6719420927769537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28876425523163807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7556921273051722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9978710296246658, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11426793776933075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7518759829493715, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42231352562347335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8373318999927324, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2430900060504686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.48178714595357985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13805644256196392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4552613055856818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08331090955137155, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5644552661266484, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7555833182123355, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35100156607000854, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9983371812254551, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8494193380096813, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7893390259588715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3764037094289796, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7457946822426593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47351501587678646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22138426324169314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13052579114741292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4976786363888601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5777638552137279, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.689340044387974, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.34874555754993586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18542293779253805, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9832634265983671, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8866303920155274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.39323880196969996, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5288042514166698, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33503845370211094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7165488831443578, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8367113404258633, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.28689026457328826, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31966327915128945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.571040011891432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0467712988542861, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28025660532237096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6299163699163739, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6030666692884523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.642986158352266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05431150521926753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25063778799588343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.44414483469145893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11633590388269677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6026573375471698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14704860633338268, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9364876375129374, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3649089213222987, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7924085352829142, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.45612688483027575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.322729394679516, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4480397438750843, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.23969811841611177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29574673686208186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10400406071215484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5618806360958599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7717403251706398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8000239622402929, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6107755832855168, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8653960918844819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34705226470011796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8619202547000209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23207007122340495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33515447319332226, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.815091544648441, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.47597705588123596, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0854396724265658, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6487995988233572, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5840005630403897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17638268475602814, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9197847428049761, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0253466192688252, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.87785178528368, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6300994870342069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6514543190237692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8066960082764463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9100808196485206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10163992740931382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24819936276724563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35677852293810086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8088607760302442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23436373415383027, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8261515050893278, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09678075996482027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6568267071938552, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3459337696019922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3379405647948235, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.796404999842159, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.430012820077482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4695513887622864, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3230219460757886, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02243323281420162, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.1361064315581988, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2237917152509903, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5983669514249697, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6057517617208028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6749357594463576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4851691440871797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5715540453497967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40092347464111255, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08712137523987828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9259128389911337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03318197576874082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.243965594618067, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6571094120593055, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6374363552677988, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6272513676773765, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.041083470314947634, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5907102496839849, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3357054002150186, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9754737113894572, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09968280290621045, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.12300022999475191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29250800378563735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1362867753753667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2915272890215872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.453817953534146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7122718797434422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8380005972477407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9056949257786342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26728091374946605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6681624517134166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.44078164639518613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8144605162384466, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07552037599976535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7647488227312649, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.46589824652682377, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11230503307351136, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.01977016744745641, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9291754296141035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08874975113310324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0264703734444256, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.18435888359651598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5891782661560925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42920696813030523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10369552742021804, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6146455353866869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8542243397042855, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6336204045109044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49388830830056385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5898330991632112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9241069937888684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6643883119076106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5520115841354571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8314947933136803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5639654097108981, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7993084281082443, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8572058776308584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9873351465179352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42435221747250496, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5700816197892864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6786688182549625, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7651235185417411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.632579015745351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9817247761401446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.028090746211493434, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5537508747432787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6259669217106296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8512708176107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04481204811372441, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3286170852097834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9905471693141656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4456655117331034, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7169896664106961, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11224855617470686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4730682656142122, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44008882337788235, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3063932001447649, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38825295549949357, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5049369814752509, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7589862789604738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23939527139643313, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8147368308451053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2568500374965166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48818327225374714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36545894335810125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6150688266985638, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.862886172787857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5037389089467648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7195006765793044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8266287493884044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4823006637368876, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2722284435598541, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5392818987849981, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9700248422312245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6242053741736349, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10604065352366376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6690366225864037, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.908614585579393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05068207470751496, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5087102850801244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42290417553806314, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.07613599138315563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0698301706394342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20430910046520556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.767046013400293, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.39098007041866945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14997361754813499, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12489117640349812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5002581573011422, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34065012400497197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.89026141579188, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1818340274083008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48880119492244933, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7557028085150019, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.06449148557125772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3572208326269357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.34310289965244856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17453465878721275, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6908523424845099, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3830703190525464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5232773449745016, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6991028245491946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4331710124455155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4462515333072705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.487489771198786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8458116567762548, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48554398033596224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09159118132672939, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5545176825118976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8474652009210193, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9306160287257035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7577483395526774, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15978941617944464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.515499787385977, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4648771452810083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8832352690067262, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4029864316231162, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.466142978163288, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.25229598161364564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6209333822343599, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1278879712306591, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8717726049345103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2662674729137646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.060785505952728025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8542760444889355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2992088878267545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4583670475408361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5996544953287677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8294281527085625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3303671946796223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6953870599189083, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17764443615065573, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.864275299896508, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47212408533404115, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34531529446134845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9719929698386878, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9770565456081213, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21308333270285407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12876663007615696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.36731102623933354, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04206105917345648, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.29844698072417075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03998260264733311, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.92324915553944, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5320045799804183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09452799406600731, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.042364187321803914, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03614100809699061, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.022606841819251544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45118369752017284, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.039739773621950025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.663590130194837, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08477465481764335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33582098341061606, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09232904947686871, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2311409328934073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09583680242416981, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0820136991349989, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.335133317154765, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08522706360429777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7021941143188306, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4101782023604197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3926395305063639, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.49625041605002895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6183723649264778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9753039960810426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22282192380166177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4501903083410328, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5532359273520597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19663611442997309, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6592389790655067, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1791390519640923, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22115524455715674, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0010122579535050136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07106171110978154, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.26848188310081644, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.810401291093251, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5018982404380234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9068660180419907, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9198736736279145, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08823937921496094, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.041577871876870454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.030891123249465302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6529587974433666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06717869277452304, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7292239606636646, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6563936927888809, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.51199041989532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8342323477568767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23169153436892476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3512635419915524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3926279630181566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09146031347326655, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11865462107884683, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30103943799774835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.29468461690523906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.323074546863205, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7105831559477165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3634000459472577, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9719142882925924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8494742710510048, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6424714869097508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.056797165021906126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8447851958819592, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.971598838509941, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.018984828270161236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7227239254373106, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25234110613697425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7513320598865283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4553006685406116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0030122813451698427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.518726815706396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.19054180702592416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3088322912115715, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.020938305863544393, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13240605718294707, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3937107529510451, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2799112387482967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.32986257561076626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.25184762963094975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4864490147247469, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.4887118896727567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5905614401304007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5003093434827937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33775838666733726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46148458655514446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.689340324572471, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8598504049175608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5265603337138245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4380623594747173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6206667652327325, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28039855695671023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.848601370524724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1072535212954453, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.13127662903550585, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4403946169880366, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.870694455815201, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6911775527442994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3137610262066819, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08380338426414324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5826065633097062, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.3034965100217484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9541043542652381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17212156255961153, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21034498583352312, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.44216591249264714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6766091486669994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39251416312010523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04063881797172231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6052791927622128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7036559828310502, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9215837217201444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5202762636236242, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4653470618170843, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40523666981524475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.46057864747723665, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9080786052964376, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9029165407387243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6530929945486583, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9620961323951742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.493499603360791, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.19228312654050184, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9535657686869556, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33912538679817095, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5775444123871607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9182071316383535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6571998805502131, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7917914202715035, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.047067523064789896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7557435956799785, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17435482888393494, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7567897006266675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9741199780515117, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1077483344575374, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6750118487405925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19390964322583382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17564492381437025, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9063861914800024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6265997703633137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.908521842841352, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.48075729643063747, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.0019083228459837454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23237349239507288, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5685928529645401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14277453436245358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16547755012176424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6462077734037472, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9022722652377129, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48633427314741384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5524678514837111, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9553265592574687, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06562402921045818, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28411329632994753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9469467175932091, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3923494867731998, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27603872498184945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.22507940160445106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6377464153518273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38681651455875365, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4148983790308327, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3878517677660849, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9204952450004804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8071091085334341, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5226009263093079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8526145814194961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.598332086092163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9059405484985752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8261773023278793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16926835913648186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5234576962744215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46853357704304965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11892729638581523, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4707320786563789, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8810635691312456, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8885640367970857, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.501261360119579, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2651278378904469, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8868153263090945, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10116261767584023, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7904503523509465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3112798168573436, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.3926800640320305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25655280376080203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47474435859664155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6646339071698621, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42582986809091117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5566596404852044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7044986024887483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9170651125039344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6707923333217878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5063847432624644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08541361051004448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6038170203895152, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36315478411479685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7359688790213927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6925472027406454, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2776528649275576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.957790867618759, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23559103114981017, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6105676641998687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9638686125450551, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.03914631115466127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4402004222212632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18972001579441056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6337696926523706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13019176680595002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2916871640566092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33621957157120375, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6347173501226342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2663856647801841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8110899320433393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6730861462406381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8414992370235439, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7085121221020083, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7480415403460676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.38807090357500873, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09798558167979943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.996457803964373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7180951904506017, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5918905466760107, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7911013643572571, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6163046255865976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5639025301719396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6533259352649599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31281163036364323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1816423373327125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0019078359034596648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5275693561060504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4336065755108358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7440877346945072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7222910632575434, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2477414438713288, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31861210774058923, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12518344453896035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.886004575809545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4615923707816647, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2474774158216162, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7614362298486437, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5156090338998156, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2363812490641899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7336355015284588, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7151247311567095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6625257966724925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8323249717736696, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8832265484976201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9627830414382998, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16501488661783936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20637189762176766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9772669212973619, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7780503927903564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07954768721808358, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21695600717964303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3108062439080981, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4026777806060453, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2890090977498081, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2070610920019489, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4133643695548137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8615928438311735, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7523777696912175, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7196922457881199, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9883941272939172, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5106870230164644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6292755752426182, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4828459874437696, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35757324892775433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4221371124059865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09305789947958587, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4900131030362944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.965747961177639, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.818293751644491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8378462089711627, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31813483064914383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13875853070532673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9651880960142443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6668688029401744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8953164179745987, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7438030414708534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9903178824110845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2915984955781179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17326216518499127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20538865295505238, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9982093776568484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1432870742895178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8451719129453288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.697130955258898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8001255450911824, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9283596358692343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8414199022853279, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2255385510483885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3771937251960442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45883909972653303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15385835684605054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.804253051220023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7725671744776563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9028469621215622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7161638005816882, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8440008428541905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32029417359825585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43747185630161867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5664258836362364, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3077351985910939, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.1704855593123995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18658857636032877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07929822583999835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7347348559479132, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8886327772769975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9813827953639442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7742710974927034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26590047160111774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2190909184491736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8891197837386215, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6513423627696873, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4678371767225378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19611417606953885, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5038724048841541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8328927249432545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.004084786019004971, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5783968794413943, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49899160443947177, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14687505942292134, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3354815893617269, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.39935919206092807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8562802537226262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39412237567102726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6209275508558882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3831411828702711, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5622188262440013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5010948566064797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44546797331181653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4298708400859357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.28409488029203045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45862432042327583, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4031338084389766, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13342642062714982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4895236495797113, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9356771106216564, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9062296669832524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.931073678098961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5919249928196282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7366648806178542, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7622414815139416, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7313864120669293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5216684578509885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8228915000402464, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8563124592831142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6775545261877831, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6719597534663893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6373251946100649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8023798408849168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22423024054218388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.485605133114003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9521386361135784, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4482439170823036, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44328589647184957, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4605469184332822, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9706602310008656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4189328273706603, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9731193619768772, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9804746455142921, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9267916338098043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4312911550532743, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6973541738357263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.45834290697278157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4930950735658317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.37553488467405494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.695422353556943, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9596082028905204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7653612739080253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7091545121019152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7611472517940068, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8533819907326319, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5259024174135947, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8662064799793714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6668030339694959, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6867629183361066, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.818687873286285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07575482138099332, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3555924702067801, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9519521803038529, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18262962151253648, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8913987283950562, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8086940719351394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15431870468872666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5797740646577187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36005651567275176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.40089971344854414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5363302495704567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6854516320950401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2928937291293605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1872143924177514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6225217791377837, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7796839901312953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49522157552304846, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19605817673908765, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.31047461522768205, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.050466317193900156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8926084672381098, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10812766654300243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4947094935027849, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8317808334733279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3340166442539847, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.21207260352624768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6471033598854898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23161603200134628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7078233800107729, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4388780790388003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8208785981907605, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5867770167706872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8252712906369633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.182461480746277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7664615688363494, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8858406818257463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6245045240885161, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6229201780299749, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.942665905175806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17859120717593413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.717984936467339, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09849018290783262, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16524297418574774, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5864586955337674, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8815631079065371, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.24169900723792792, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8991864149245701, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9436722721425876, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1423660033378864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6322162068302466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33824987690058195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48222832613315547, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25446214305738435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5578438986195713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8463259599364854, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.035296064987338616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7541014084944468, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8798699861017547, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3581966882149221, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.004837588394022152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6543149680654958, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03669262856961564, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0680413389510457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.838977421501711, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5223775042003926, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6627363569689368, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06951206061414483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7895564347029327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2858645711871992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7219711079102686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9619400382899133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45036986298761095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9718519643372574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5405790467984433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5722640605944032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08651635732656882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4784372684625269, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2251387861512424, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.692170081795837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9760602018876197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0239368355488645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3405622695620074, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7319330314354329, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23025962813870327, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7144759507165324, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.33566366894680844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9851683615647764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3826933799653538, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22745080161865916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.964629185293362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9093640147445978, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3402564002602255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14266804404414857, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3375036680614485, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5669158281461195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6175353708446913, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9024696850672775, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3025552929391526, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.33233407465706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9675497053837985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7636543998231449, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9192691234643124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.016101190275957356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46926163213777605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7389554005018797, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.054958817006186766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05717210506859516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.34532127081173436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5425657477486552, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7075856014905202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7939828792331878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.966081680449399, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8085408351138392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9611769632139824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22833237346421376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.53338379765973, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7799512398167567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3364891986694374, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4069704450948255, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09252770583294967, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1472403483512268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8060936024400744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3023677042864623, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7409750503500185, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8697920914608592, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.11299175232603909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.015551682725733373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47035488615974863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6224183707233732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13429212393762624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28810022227628895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02077316120692818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6557791443398122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9617462835494259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8442705508863708, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8705952930718519, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2755987015817474, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07688089250352825, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.33944659556305834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8069552471871542, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4040408804864877, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8751461841631314, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29110049768463986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3787179685513784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9002905772431271, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.43969291594451376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9477647667630484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6233447959695828, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8217941785639513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3866161925849292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9488914419093777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1564988498254969, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6334793206278988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7784165300747596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.344343100331828, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9916176736316518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8136471379250656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6632512759571259, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16175743081179839, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09200543431812491, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5244754303615107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9797427260797371, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15241945229504927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6416934587955399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7780955838086345, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: -0.12598817032625154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7457539322207218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7613928732500925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.981717302434123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8771541878685098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.862247149583911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1037900092765045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.192356434574956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8644803731693116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5843586392266922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8626407940908698, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.856703115103155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.055184796176141804, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9484973149834592, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8902975160343987, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9396638243971511, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06062476899081659, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9832517870518256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3802394298693128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04522351213067699, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8463704788625686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05498648549350782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.059777351690326164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1026623892263745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7225846573345933, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24119030286524157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9494505525512376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4256709508651455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8673442313481652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7151699570368584, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.774582370230871, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.20879256142330926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6370139631648755, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30840452669610463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8396230768494861, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1913684092456558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5519517955780273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7808839179612885, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8113467891155992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3565095678109005, enabled: true}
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8581035144582689, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04980005298571233, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.766270705667069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19570598594385036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8568836859385001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.017934868840313145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48539327049029235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16596914728592238, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.03454200057049017, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32233296022910674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8068855560286952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23420247282348639, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.37305708456952, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6652643219047365, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2732895266735813, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6366222722916755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.220397654783262, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116694663740619, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17251725800209172, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7799191233765175, enabled: true}
species:
  - id: 0
    best_fitness: 9.247710717079302
    last_improved: 90
    created: 0
    members: [9900, 9901, 9902, 9903, 9905, 9907, 9909, 9910, 9911, 9912, 9913, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9924, 9925, 9926, 9927, 9928, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9943, 9944, 9945, 9947, 9948, 9951, 9952, 9953, 9955, 9956, 9957, 9958, 9959, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9975, 9977, 9978, 9979, 9980, 9981, 9983, 9984, 9985, 9986, 9988, 9989, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9816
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
        - {innovation: 0, source: 0, target: 5, weight: 0.21515895074118063, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.47329446398993125, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4966989253054892, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.07674845225925364, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6887705706083926, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.269203609613206, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3245611109475255, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8910980083768172, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.15149404576823366, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5797308325346406, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.48065364971587443, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5622551741063453, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6469149385303548, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8478088838132916, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8871244072126085, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.11772039538882195, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7993174382403048, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.351157689352978, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6682330639436669, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9773104218505986, enabled: true}
  - id: 1
    best_fitness: 5.045234774094884
    last_improved: 4
    created: 0
    members: [9904, 9906, 9908, 9929, 9946, 9950, 9954, 9960, 9974, 9976, 9982, 9987, 9990]
    representative:
      id: 9881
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
        - {innovation: 0, source: 0, target: 5, weight: -0.872781990588672, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6935048841892926, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7812810529363883, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6517199784769654, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.335926237499965, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9082748605625572, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.29750621481799433, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6491548030570264, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.0022774481044389727, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7160228584981345, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3350386409720869, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.39621644237502096, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5997736924994503, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5401750904648217, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8847004077129261, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.2928451341401508, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7909183437018723, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.894858459384678, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8916058896408354, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.10611269095621356, enabled: true}
  - id: 75
    best_fitness: 0.8265961680777635
    last_improved: 96
    created: 90
    members: [9914, 9941, 9942, 9949]
    representative:
      id: 9868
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
        - {innovation: 0, source: 0, target: 5, weight: 0.8344509729319765, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8379149726746631, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.49857615142545897, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8311793006740129, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.31322659328470515, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.059985893883007124, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.25212494942441177, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6590927113170688, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.102607918322424, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5951785578139062, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.03232989619857185, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.7544271215031133, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.48025703886059734, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8971718233188388, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.3331789973135715, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8340457375979706, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5765477437677775, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9836208820147303, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.12186491532484323, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.626601406453628, enabled: true}
  - id: 80
    best_fitness: 2.3584142901450873
    last_improved: 98
    created: 95
    members: [9923]
    representative:
      id: 9882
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
        - {innovation: 0, source: 0, target: 5, weight: 0.7265667934621758, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.12325523914051884, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.36228687956979955, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.21913016564530263, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.669715746868699, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8157862489356715, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5213224276252026, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.35319993832256924, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.24166915217458884, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.24785298212645013, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.21448315191399203, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4304990155436663, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.2812279400221771, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.2888042830220805, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.9976412225980074, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.522536065410051, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6717520417783298, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9500996037075258, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.461550912806564, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.07276165518588917, enabled: true}
champion:
  fitness: 9.247710717079302
  generation: 90
  genome:
    id: 9007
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
      - {innovation: 0, source: 0, target: 5, weight: -0.08878179707064149, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5950329143294892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.015725406146568144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3671768071461481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23089589756980589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9109567625766366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3727968438160525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7720343229693782, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6874380357942136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5640866107470885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12763313017314948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.472527375807698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11545715343743179, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8318018766503954, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6457062238862639, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44889945189583713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5651446715729724, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2894385092302598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3203902059038686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6982095088042661, enabled: true}
history:
  - [0, 2.8910152262457127, 0.047841719058197354, 0.33856638094353664, 0, 52, 4, 6, 20, 0]
  - [1, 1.5635909585813188, 0.021091531240926074, 0.16419452179176797, 0, 184, 5, 6, 20, 0]
  - [2, 0.07894240589776272, 0.001040355653174584, 0.00819137247603023, 0, 276, 3, 6, 20, 0]
  - [3, 0.008251925417598708, 9.632153550985673e-05, 0.00082523269165159, 0, 367, 5, 6, 20, 0]
  - [4, 5.045234774094884, 0.050536106204175396, 0.501986563359637, 0, 448, 4, 6, 20, 0]
  - [5, 0.2717612699560974, 0.004569603824811586, 0.03133100622023409, 0, 545, 5, 6, 20, 0]
  - [6, 0.7516107653029404, 0.021227252547356225, 0.11877540564763076, 0, 674, 5, 6, 20, 0]
  - [7, 4.540201358617094, 0.05092984613216463, 0.45451316761910504, 0, 719, 4, 6, 20, 0]
  - [8, 0.5373312978964175, 0.005373916362329468, 0.05346372859592165, 0, 840, 3, 6, 20, 0]
  - [9, 0.6264835546379695, 0.009671365450708288, 0.07063577326457121, 0, 958, 3, 6, 20, 0]
  - [10, 0.43124132398401527, 0.005340720464890802, 0.043756516601450045, 0, 1061, 5, 6, 20, 0]
  - [11, 1.3940924919730044, 0.01499629368809613, 0.13884166995792707, 0, 1105, 4, 6, 20, 0]
  - [12, 1.879016230625392, 0.02955513909414971, 0.2009843625586069, 0, 1230, 5, 6, 20, 0]
  - [13, 0.4935456783123932, 0.00495004551957922, 0.049105883547229584, 0, 1321, 5, 6, 20, 0]
  - [14, 0.5584752834930622, 0.00558480416754472, 0.055567583942935934, 0, 1455, 6, 6, 20, 0]
  - [15, 3.3345930973686224, 0.033413364543911764, 0.3317814347166751, 0, 1564, 5, 6, 20, 0]
  - [16, 0.5434197621139265, 0.005989419137272638, 0.05417003902808342, 0, 1682, 4, 6, 20, 0]
  - [17, 0.8224671393116362, 0.010427609673555382, 0.08247140657705647, 0, 1724, 5, 6, 20, 0]
  - [18, 1.5032129845046636, 0.03888034467366947, 0.1885646787284791, 0, 1861, 4, 6, 20, 0]
  - [19, 1.1466356701120088, 0.012605318440905471, 0.1142070314093064, 0, 1910, 6, 6, 20, 0]
  - [20, 0.48616530939732333, 0.014669903896213397, 0.06670742621945258, 0, 2023, 4, 6, 20, 0]
  - [21, 0.001321080149014029, 1.614763596341266e-05, 0.00013222464483697937, 0, 2115, 3, 6, 20, 0]
  - [22, 9.20497404365164, 0.09221397738362282, 0.9158674825967953, 0, 2206, 4, 6, 20, 0]
  - [23, 0.011286379072907284, 0.00015897587735844566, 0.0011992016617511944, 0, 2345, 4, 6, 20, 0]
  - [24, 3.041591844293115, 0.03933904394814516, 0.3095627752699501, 0, 2404, 6, 6, 20, 0]
  - [25, 0.0013167907975379504, 2.571069477187263e-05, 0.0001485541093350807, 0, 2595, 2, 6, 20, 0]
  - [26, 3.5858291851247728, 0.0389963340177844, 0.35737549477795927, 0, 2618, 3, 6, 20, 0]
  - [27, 1.4323547765933584, 0.014903133637756116, 0.14250531410253972, 0, 2778, 5, 6, 20, 0]
  - [28, 3.275912500216473, 0.03565758783776357, 0.32689506724817863, 0, 2875, 5, 6, 20, 0]
  - [29, 3.7454405478432777, 0.06164841411371211, 0.40995110690356523, 0, 2944, 6, 6, 20, 0]
  - [30, 0.04839395956908299, 0.0007385203561085514, 0.0051539419732226244, 0, 3019, 6, 6, 20, 0]
  - [31, 0.00019804504740967766, 3.8607680076720995e-06, 2.213019700124752e-05, 0, 3111, 4, 6, 20, 0]
  - [32, 2.3592806976147362, 0.02408419688690574, 0.23474545677523373, 0, 3298, 3, 6, 20, 0]
  - [33, 1.0393523309934447, 0.012971678926589498, 0.1043657945657051, 0, 3304, 5, 6, 20, 0]
  - [34, 0.3489366634634465, 0.004253909150571766, 0.035400365325594235, 0, 3407, 6, 6, 20, 0]
  - [35, 2.8026897372323485, 0.04198270969785489, 0.3101984819831688, 0, 3558, 3, 6, 20, 0]
  - [36, 0.03840922406817637, 0.0006498528506486294, 0.004494701648188487, 0, 3642, 5, 6, 20, 0]
  - [37, 3.6300175219932185, 0.056206648423982125, 0.40501883488839463, 0, 3764, 4, 6, 20, 0]
  - [38, 0.0028161834370114026, 6.46418983912454e-05, 0.00035418225414947374, 0, 3801, 4, 6, 20, 0]
  - [39, 0.002064334599689518, 3.9735536467127846e-05, 0.0002318515287661586, 0, 3954, 3, 6, 20, 0]
  - [40, 1.6110047121212763, 0.02232535713466548, 0.16422938838651438, 0, 4079, 4, 6, 20, 0]
  - [41, 0.41203504774285615, 0.0041428237057291005, 0.04099486167069046, 0, 4132, 2, 6, 20, 0]
  - [42, 0.3943658956390412, 0.004108819159323723, 0.03923198979650954, 0, 4222, 4, 6, 20, 0]
  - [43, 2.3775284788629403, 0.04696008650814663, 0.25646278388805854, 0, 4368, 5, 6, 20, 0]
  - [44, 8.750622197702778, 0.11913440046841328, 0.8892325907217702, 0, 4482, 3, 6, 20, 0]
  - [45, 0.3943658956390412, 0.004170829814976206, 0.03925270945900449, 0, 4580, 5, 6, 20, 0]
  - [46, 0.7636110206096518, 0.007689320267113371, 0.07597480421387885, 0, 4625, 3, 6, 20, 0]
  - [47, 0.22466409434403767, 0.0022593197556589287, 0.022352875743897906, 0, 4701, 5, 6, 20, 0]
  - [48, 3.0306387733994926, 0.053938580038443575, 0.37166413863195713, 0, 4829, 2, 6, 20, 0]
  - [49, 2.543945432193751, 0.03675236032743498, 0.26651507366196386, 0, 4931, 3, 6, 20, 0]
  - [50, 3.4377458700118544e-05, 5.247383026115841e-07, 3.813361810392548e-06, 0, 5067, 5, 6, 20, 0]
  - [51, 0.7106214461491989, 0.007175416449662305, 0.07070043331807344, 0, 5118, 4, 6, 20, 0]
  - [52, 0.16545428286083338, 0.002124316594474234, 0.01665106934204438, 0, 5272, 5, 6, 20, 0]
  - [53, 0.08500935771191559, 0.002065229592229775, 0.011787069162553072, 0, 5378, 3, 6, 20, 0]
  - [54, 4.5375218334604615, 0.04539814161752988, 0.451475450323533, 0, 5490, 5, 6, 20, 0]
  - [55, 1.143076508322482, 0.012729418635036944, 0.1143004833033253, 0, 5596, 4, 6, 20, 0]
  - [56, 0.12162768047902608, 0.001218826531461427, 0.012101556465555052, 0, 5665, 5, 6, 20, 0]
  - [57, 0.046999031405676274, 0.000642672885036249, 0.004812554931283118, 0, 5779, 6, 6, 20, 0]
  - [58, 0.33680857700473216, 0.003988193838457802, 0.03388849833068985, 0, 5826, 5, 6, 20, 0]
  - [59, 1.7428296068481686, 0.02296698935922755, 0.1759844914916339, 0, 5966, 3, 6, 20, 0]
  - [60, 0.9613638805094062, 0.015770646893565075, 0.11266873867456569, 0, 6054, 3, 6, 20, 0]
  - [61, 3.897680032926961, 0.04479256447791086, 0.38924102059172594, 0, 6176, 5, 6, 20, 0]
  - [62, 0.002335979871586195, 3.396104794183258e-05, 0.00024923040690193345, 0, 6222, 5, 6, 20, 0]
  - [63, 2.7138704192588285, 0.07004037480393645, 0.37604707024583156, 0, 6326, 6, 6, 20, 0]
  - [64, 1.4325766647531517, 0.024521710851251495, 0.1692672790986238, 0, 6437, 2, 6, 20, 0]
  - [65, 1.879016230625392, 0.02552775132125251, 0.19719403539167146, 0, 6528, 4, 6, 20, 0]
  - [66, 0.7516064922624239, 0.008734225261872538, 0.07562177262722904, 0, 6653, 5, 6, 20, 0]
  - [67, 0.005124580042385126, 6.860943379657105e-05, 0.0005178405178858279, 0, 6797, 3, 6, 20, 0]
  - [68, 0.27004025893103367, 0.003697571276781134, 0.027820161272641912, 0, 6893, 4, 6, 20, 0]
  - [69, 5.122773215041668, 0.05801435935433664, 0.513380837907271, 0, 6984, 4, 6, 20, 0]
  - [70, 2.16706133363075, 0.04512078872702154, 0.28934037567305065, 0, 7009, 3, 6, 20, 0]
  - [71, 1.773849954373506, 0.018880530644058695, 0.17655629342420334, 0, 7130, 4, 6, 20, 0]
  - [72, 0.01636098779182396, 0.00029769496624311843, 0.0018529632125925584, 0, 7293, 4, 6, 20, 0]
  - [73, 0.5273320315119966, 0.00848011531704347, 0.06075605147381897, 0, 7365, 3, 6, 20, 0]
  - [74, 0.0010760489974952743, 1.09776602141483e-05, 0.00010706390625047217, 0, 7429, 3, 6, 20, 0]
  - [75, 2.499440167220888, 0.029715455541342996, 0.25108859807266404, 0, 7575, 5, 6, 20, 0]
  - [76, 3.1835674740129933, 0.04691017662728145, 0.3459862918113158, 0, 7647, 5, 6, 20, 0]
  - [77, 3.679949419977345, 0.03682380638710887, 0.3661479567376678, 0, 7725, 5, 6, 20, 0]
  - [78, 1.98624654419647, 0.019955292880489167, 0.1976211889638223, 0, 7844, 4, 6, 20, 0]
  - [79, 1.6154825101687607, 0.016754590250781302, 0.16078723613136037, 0, 7935, 6, 6, 20, 0]
  - [80, 0.4945549352603485, 0.009956703608924306, 0.06755837881076067, 0, 8055, 4, 6, 20, 0]
  - [81, 0.3943658956390412, 0.006143371157356176, 0.04460039381220824, 0, 8105, 6, 6, 20, 0]
  - [82, 0.06906340620692027, 0.0008421025588853789, 0.006919337848083576, 0, 8294, 5, 6, 20, 0]
  - [83, 0.006395691396775649, 9.174992265993616e-05, 0.0006596793804942855, 0, 8336, 5, 6, 20, 0]
  - [84, 0.23661953738342478, 0.0024022773160721645, 0.023541247657132384, 0, 8493, 6, 6, 20, 0]
  - [85, 1.3940924919730044, 0.01809477503021172, 0.14375925448540752, 0, 8559, 3, 6, 20, 0]
  - [86, 1.9321384204037746, 0.019322866327718992, 0.19224519671190501, 0, 8618, 4, 6, 20, 0]
  - [87, 1.5543305240722947, 0.015596900776717292, 0.15464895390936165, 0, 8769, 4, 6, 20, 0]
  - [88, 0.19116579054693927, 0.0026813292994944506, 0.019748872632589804, 0, 8853, 5, 6, 20, 0]
  - [89, 0.11978745366896634, 0.001231470327020972, 0.011917060158995865, 0, 8956, 4, 6, 20, 0]
  - [90, 9.247710717079302, 0.1097874818914103, 0.9275485470394816, 0, 9007, 4, 6, 20, 0]
  - [91, 1.1040583734649183, 0.012617871269614, 0.11012731932751509, 0, 9110, 4, 6, 20, 0]
  - [92, 0.6121632079308292, 0.006170479225701673, 0.06090649647044839, 0, 9268, 5, 6, 20, 0]
  - [93, 0.004689306124523146, 5.761324781182739e-05, 0.000471939089943246, 0, 9340, 7, 6, 20, 0]
  - [94, 0.023971354666480968, 0.0002794134302835894, 0.0023956191407352883, 0, 9487, 3, 6, 20, 0]
  - [95, 0.11630553143102491, 0.002061037185688636, 0.012908383412522493, 0, 9503, 4, 6, 20, 0]
  - [96, 0.8265961680777635, 0.008882234272041427, 0.08240819764107779, 0, 9660, 5, 6, 20, 0]
  - [97, 2.9118611604726463, 0.03465114178222851, 0.2943187779618828, 0, 9768, 6, 6, 20, 0]
  - [98, 2.3584142901450873, 0.048670384973150106, 0.3104093272563791, 0, 9871, 5, 6, 20, 0]
# checksum fnv1a64 bbe7ef4738654c9c
