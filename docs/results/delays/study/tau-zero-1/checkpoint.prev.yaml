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

rng: 12881686688298103543 17798819790447112899 4266851536563836265 12473140275736850097 11751316237758176258 10616867908143476799 10154997607754843909 16666218350044669797 6171347755174943791 14358519448220397623 17987161200105415107 16696164640939463660 12589943718415158861 9897009266569700846 7394012074717387431 10643314758209328483 16452304761450231958 15743015778633865318 1741431403498597987 2475698433202047923 13371296241673159745 16860061002180392830 17382046216371645282 4519945163329179274 3853251462765582365 4599728123326643629 8737360124241396430 14886843467744957236 16194660138182137465 6046949121380419252 4102515133472314752 8669318216604498897 13336762766549760698 4453568933220575165 15206115077352231603 9305349660808003439 10511931305859429921 7660940416882984332 10663421611195533316 8497176881202276973 15104986048432160335 13132872467796323166 12858447932380397642 13923601831677633794 14622911427865837414 17179141176536418388 8112630678558809551 14467665706962454632 532799495042622203 1352142078009331340 1354180190437707045 18012628237792360148 17003673416748315619 4698993744674832295 5510366216969414088 12588560890090154418 14757846020180668168 5880598369853910355 14327785129293051205 16525743887260715126 7657969216916747281 9073721639320887558 4377334953704992301 13964360919278544560 8864630736582011165 14688398106719061606 993696858306872504 12461463034819428310 394938957273176149 10685309720391461112 5109139714447142355 14819423620017875148 15887276631184110074 13122980509893689070 1854791135236824829 12800532039934317751 14946556709188614553 15828154629547662129 9741958894359782162 7420750957983552831 18292391465784491698 12905769859959363157 1873255842280604766 12390097050118838482 5594231759740704835 15421444818636637575 2510167495472702306 5387740454427900208 8440962983073099668 16297263380026917506 6181873445194568331 2484549641455172430 5341255981380607471 13302151808700570129 10273105816897094086 554017624338780765 9201441025678667792 9849646064062229215 17574099555196251357 17604109098702883902 8722039724368555629 1781318734412990856 14088507105399075783 10972157850543232558 7830612824308982273 425181112408474739 9594960369000448830 11841023317896530423 6601955229517693796 475736025614886588 7681616735959615350 8040676918737310653 5373549647864324962 15823372589017222366 8407646196796970514 14930478133975568415 1884387931154696071 244931533784913739 5580087764015568678 12069795442990293498 8057347518995717232 13141720497462835403 3938286166253086257 16811676157433028162 11141517539145113669 16531111849771166307 15906844605726244413 7988420713644963139 7505522262537768556 16163679384161806441 17420602008573650996 13249553394613256928 11171476711500251029 13182886340454259609 4614130489199713206 15633827201425038999 11284460756203015275 11509748476840901207 3148656853890910425 13146080388842094939 17886999711029692597 13573277157783867108 16778524502564098256 1281060196471867147 4387263443953758161 5888090162268967585 104665036862118623 4934823513313484649 10173892549458418714 11064360841430160018 17508321198154974079 16863017626814761298 14525121614419300940 17945784643107404159 7714771545249848147 5677608660545328159 11506414291751649493 381207760650586852 1818365040680614648 6250735657452513135 3948751590803197670 8800085429076103076 15383475400886420651 17933282986956075166 15907937487467848092 11424145277598211928 11343020556042785622 7756219098976284154 13712787238386085237 10382680446444531951 16240720652370894783 5969160619528902153 5049876922605527278 142205836689346351 7548499653459273009 2290227659486944680 10407195280005537878 5597267185790744237 4587702369285936082 12921681496476741929 6940216012123865905 18334086892253541101 13889725976811638029 14826861485096190824 6314354222141552215 151589403564354543 1549444771693420001 14687352937843983295 4244120784114083428 18010434159312683680 2215425777835574654 15332385631077274416 16046124264394548951 2411873008788259153 15925608221390188496 13037333736691266635 14903929652356741909 235797586522372340 17303621200222323742 5740552264615656181 6290603595158773644 6534318710299307567 5871969765658910536 3549009980464790410 15559574714687796788 1041819552027538976 18010678451649604697 4673762306821862475 17834917834487866688 2844470083694325843 8862868004722197057 3428337038303856582 3064364957577070026 10656154549253889474 5172710500981047287 2362538085892586183 12225458675837131156 16734213651954653479 8903704318035067819 8238436035001067400 1676072218802606017 2215168106344550693 13892962675152703698 14381356046768086179 5526140497347809691 13502838841244755658 7044051257553857135 9725557379558127598 2217316094804498293 14266973327446230040 18442465501025791819 2721167302527931931 12870345435359692637 11673003485201508450 1249603100560973735 11772285546344512414 679949015102583523 17433260733830832474 7769008925024092069 11593316157780383309 1969167556691088575 12633511819181486857 690756625694837076 16354632284882642395 7595871249332039211 9466460767369146231 16633043864274897410 7320497925889525131 10074162046967662399 5977313453607816211 2748593417517106299 16622145114373352104 16470129088399017192 17516156485888395811 1281213538303538564 6130536375239526005 9414337019477318596 659019368206086098 10664050028406414104 8305769895322856571 12371502611955585259 13084173766547235693 16255378879773284742 5839539208022521848 7137307143886694685 7464161184798218249 10328679148513377145 6963142126698377360 13440623104728989684 9719166980589331278 7057763023255562332 6212565258558409649 18307024128706392018 1136854772771922573 87423070667620207 13768046424075500102 17863888313686041218 13416151523732292548 12853440958137722225 8110529363034689552 13851367819341719566 1096113957175032740 4889615726538640963 12777282325928771271 16698666094854112400 11802833068916522764 13117313217403323700 5096690832791599077 6345970043018362344 8422565265449937659 11150017635300440492 8775580681794938892 3826479626570129574 10108001400422836822 12754111033332350534 9744108760695109023 18129191793664808155 5686236557108190451 8106498495335667319 1977113557870553879 13725747870028754333 12994793880612004472 18092803508363849617 8430840370322221395 4010032430854565395 14245388115110890515 16656678481033442980 2023463659891889111 7214232488125024019 9193905877575586330 16258190776397617477 13835060090256438413 117
next_genome_id: 10000
next_species_id: 216
threshold: 6
innovations:
  next_node: 16
  next_innovation: 34
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [1, 10, 22], [1, 13, 28], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 15, 32], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 14, 30], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [4, 12, 26], [9, 7, 21], [10, 5, 23], [11, 8, 25], [12, 6, 27], [13, 8, 29], [14, 6, 31], [15, 5, 33]]
  splits: [[1, 5, 10], [1, 7, 9], [1, 8, 13], [2, 5, 15], [3, 6, 14], [4, 6, 12], [4, 8, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34645705852984165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2544913644303186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3252539783381836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6061665375406076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7748328653435699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4345430605473252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734292733345009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3393855025096495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2537398184793901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7748328653435699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.863528930279269, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5632008891895102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7253131553663182, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3061881978846182, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3942399074645781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3046458463397341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0730580222270467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3231970803245572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6842878023897709, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8124048742841828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3314416600412383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9702054267105387, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09627528298936583, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641215618292751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3469326367816526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5575333098003968, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.029432969898050776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013082171744522975, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14664378560057179, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0313745256657043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7793405708921344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.093059362201884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07334855853836852, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641215618292751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.160304785215819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20998223366433733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05576730255189666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10024534842920065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6103749801525014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6817487474244857, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.331664944577386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6019961006115784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3889065063492273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.970206520731771, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2942251524593, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8867307944552003, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.663246028002917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07334855853836852, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2409880262053188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3554830731164549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6019961006115784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7928973230544365, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8688646304769525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1240351762003042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.160304785215819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3962974074376764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22549481537100557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2680686704707616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2294787834044567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2621082582572345, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4446693375767126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8688646304769525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5080558934623927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832752133890874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7682982375952205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6667654714437642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.217731190548542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2686368472605621, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5271340053319276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8278267980029073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.375604215108699, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5986309165307664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38354936244190874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.109371525686318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2944554931875603, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4540433116957767, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641215618292751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3469326367816526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1618918106931546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1923203703884937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6103749801525014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4526292217735651, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5754022377651093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.331664944577386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9790723021605061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6866083833082366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.40372886367807914, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.698757404336292, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0313745256657043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3765230578223175, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6024609846704923, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5835807732619533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9169332289163873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9840213382955385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5138607730800482, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7288487833176207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3262220654657162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8255767135143701, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.989697753635594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38354936244190874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.32232458797885283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18870001000153885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.109371525686318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.305734696084667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13989204117119458, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.854367073081632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.160304785215819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0515179550114824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3380333727551821, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3839678703949803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5038247930074484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3889065063492273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8688646304769525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6090799102421784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6082778425096951, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9645828782964441, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04732963291965109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10231460702548839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8389070392570515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.046662339025258265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47963355169398963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3839678703949803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06379149287810626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23262914120984285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.961438828241078, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3108325399383354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2944554931875603, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3602759708356277, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9645828782964441, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6293034796078198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.524267884633908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7748328653435699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.055063823728946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3889065063492273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.171838772797933, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.434279348317221, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4072438317286615, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4508846446538115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3942399074645781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0621180989809524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6819956566348577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18940516373067906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3314416600412383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.920881744982984, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4033454580924928, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7624937935465512, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8203593163575442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5107341953699636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6900028378718734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.029432969898050776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.930906944233701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8973147791252463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6019961006115784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.018498307480096454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16735781940759042, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31255914032057036, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9332952375236852, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4266030472405773, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.913378272610188, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7030677741849498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3712961418359231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9840213382955385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.187076555896105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.290331082636846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3262220654657162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.39999654940178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.035094836316373, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38354936244190874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.508433921252262, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.35422755261039185, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.109371525686318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.305734696084667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40815856416169305, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0173395225461053, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771056055304321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9647200526654687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15548532435739412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22740140647695894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09996502091564685, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6374709993594543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.495330704286531, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.025081740067516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2544913644303186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5132422858554433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6061665375406076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.999605271202129, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4345430605473252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734292733345009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3393855025096495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9320480244216207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8551402835028632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.014488767653284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20273797608567234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5631328383529595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3262220654657162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.305734696084667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.667154418083718, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14251811084879662, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34645705852984165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.160304785215819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08661170329600995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6061665375406076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8683658563173434, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7722540167888625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9365900310324844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.030043885456196406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5537412617761815, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49480973292042496, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4419303959767853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641215618292751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3469326367816526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09225588590502332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.91039651127741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1923203703884937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5832949798735947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.029432969898050776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.331664944577386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7436814515479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9790723021605061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7384216812593645, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23262914120984285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.698757404336292, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0313745256657043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7793405708921344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25488818214220244, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1240351762003042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22969721721859815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.160304785215819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4580994909511121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.637445059272517, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3535452217950898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10557545446014371, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.018498307480096454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.28861125437617724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.34900136436513823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49138326604133553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0219725323019757, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6341940382661442, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7951875615793984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6819956566348577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6842878023897709, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8698187386929624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.667154418083718, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641215618292751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0165776424207134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5958206404914854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1015214537283622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1923203703884937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6103749801525014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.029432969898050776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6689684822939452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9790723021605061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6397495230209578, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2746956016868627, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.698757404336292, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0313745256657043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0281929301735668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.130349032914203, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07334855853836852, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.32659929176595015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10231460702548839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8015958954579061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8295128829043583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9311632523392592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2620275111424277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19799108045417074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0084681475600168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0979693396814834, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2095693205476965, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6059553785405292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6082778425096951, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.591330960267245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3166898465792729, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17741871738621706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.698065182849487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6019961006115784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9359529732043403, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8199081672502686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2340316840372596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4362553664922544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10231460702548839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8389070392570515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7061654160881712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.462520960552944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6061665375406076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47963355169398963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.644689708824462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7748328653435699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.505332615228547, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4345430605473252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.55150185380982, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6059553785405292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6082778425096951, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9645828782964441, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1240351762003042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27035894814153527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0482479039951873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4110518706404688, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6019961006115784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3982035322977535, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1110584377012585, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771056055304321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.699108004405647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4070859203516177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8619386700255304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0172379041854074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0820369260402827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4055952405882923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.0084448891767517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38354936244190874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9839835638167246, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7280317586687084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8196581884852854, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8341431723203165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2601421586975617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9131162282021166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3252539783381836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6007511713664544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6001643782407062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.644689708824462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8278267980029073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3839678703949803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6189603693881697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13868325274025944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.31962235075790457, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10392186104435663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7211521159023923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8378189568425265, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18281163106395665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8257300562380687, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7379441874000212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6061665375406076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6296286503986311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7748328653435699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.4679247785330607, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4345430605473252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734292733345009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.045991339519569796, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.663591593642621, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5442288155953355, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8707131641442085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.930808177093329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5721997764634474, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6257902392112942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5107341953699636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.788849177219617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9081708702200909, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.930906944233701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2718489961348416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8973147791252463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.018498307480096454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.28861125437617724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734292733345009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49138326604133553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8497361112671116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.913378272610188, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23148180320330206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1029412483801924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.863528930279269, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1535300756514294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1608494652563305, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.093059362201884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28544965607138506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6103749801525014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3971173126537486, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4055952405882923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.863528930279269, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5568729182929251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9066490041750437, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04144199782389135, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07334855853836852, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8707131641442085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3942399074645781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8318256528723116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5107341953699636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6900028378718734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.930906944233701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5162234420345115, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.018498307480096454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.28861125437617724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.47801024256441554, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4763379032938215, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.913378272610188, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9451116711918719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34645705852984165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4216713215048566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7862956922008697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7271005291566854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9760538275788475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5524743414235717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.014111317676949009, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4345430605473252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7934555285018141, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.38599053833650404, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3249114867790951, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3393855025096495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08522751860407585, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8484634147211881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.027547834058137488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9878587915697665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3252539783381836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19051716231545768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5905803225764307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2007855067312871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7748328653435699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5808041438637122, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6155949702917844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3054011563692506, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3937996331454858, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.020568813332288327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0152568831130235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.217731190548542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6644714904537219, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1654386938986538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3839678703949803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38464592908215334, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23262914120984285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9246789842396222, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6059553785405292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.667154418083718, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18508714608710308, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6147564576813108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5688480095836301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.236146731087734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14605811872143826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.217731190548542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6549808662467411, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0010247264528545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7748328653435699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4345430605473252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23262914120984285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6534071606297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2501056690618725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4963908028128864, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2944554931875603, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6082778425096951, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641215618292751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33133938483513026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0005011957176896398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5863019959631417, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10038326442024723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6103749801525014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.029432969898050776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.331664944577386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9790723021605061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.35101150080249127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.698757404336292, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0313745256657043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7793405708921344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07334855853836852, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08518991797501446, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9840213382955385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0820369260402827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4055952405882923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4088462101369338, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38354936244190874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20831857454611638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48708169756060893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35190997291737475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7492999367099635, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.093059362201884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8707131641442085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.930808177093329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3807340871260838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5107341953699636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6900028378718734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09898864862353514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1350727153689348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1754557222066815, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5804237574084028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6729020882315577, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734292733345009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49138326604133553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4275917822149853, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771056055304321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2491897436237347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3252539783381836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6061665375406076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3262220654657162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.035098732903278, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4345430605473252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03447735197370433, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18870001000153885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.109371525686318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12928033796712587, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641215618292751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3469326367816526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.160304785215819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1307348281785563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1923203703884937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4686407564758066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.029432969898050776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.331664944577386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2604442361192545, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3889065063492273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8716194447982538, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.698757404336292, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0313745256657043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7793405708921344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.33110678222283874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07334855853836852, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8345422750318405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8389070392570515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47963355169398963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8278267980029073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5945671521212565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6189603693881697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9298613266298476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6082778425096951, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8707131641442085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.930808177093329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3807340871260838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9273504472576009, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5107341953699636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6900028378718734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.029432969898050776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21491353189468265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1350727153689348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.425619022472711, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5294949274774046, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07417350719595409, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734292733345009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05608983209568745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49138326604133553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.678236012950993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.913378272610188, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34645705852984165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3807340871260838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5107341953699636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6900028378718734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4306026477233895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1350727153689348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7331534064099694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6087444940568849, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4345430605473252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.28861125437617724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734292733345009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8758800220050353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771056055304321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8237560830256132, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8619386700255304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8679046850528624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4055952405882923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2822982157355174, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03837534843727064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5347258100955863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0457024783896807, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10231460702548839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8389070392570515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06952593040800834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2710281470591109, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.217731190548542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5139842702981083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47963355169398963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.644689708824462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8278267980029073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.126461811843594, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6189603693881697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6393647811365932, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23262914120984285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5913359044353714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4164082864401486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.842422990584506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1197216332025009, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9645828782964441, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10231460702548839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8389070392570515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09263440874794715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05368493319621925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0781622424476565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47963355169398963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.644689708824462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8278267980029073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7686813363699625, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6189603693881697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23262914120984285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7541365678690393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6059553785405292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2944554931875603, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6082778425096951, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9645828782964441, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771056055304321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08765424241285524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10772894813406075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41834819229512815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5720937576228435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6819956566348577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6842878023897709, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07217686662255363, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6445310259534407, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3589612701396585, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5267948345317617, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6004286532793331, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05146367002394503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24686247557556362, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1923203703884937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.331664944577386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7127902210814898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9790723021605061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.27459058863373903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7793405708921344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.093059362201884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08563289008768726, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9840213382955385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0119151260603516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0961272181881487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6819956566348577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7906888498753232, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3314416600412383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38354936244190874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6215813724194212, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18870001000153885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10564748707603312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9569114327293684, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3942399074645781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8389070392570515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1752204117970712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.549462424533678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.217731190548542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1297098338491436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3474310463042972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.644689708824462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6881134838000424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.126381534701768, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6189603693881697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23262914120984285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2944554931875603, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6937698314983171, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641215618292751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.930808177093329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8566939696504678, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.91039651127741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5107341953699636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6900028378718734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.029432969898050776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.930906944233701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1350727153689348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8973147791252463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.28861125437617724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11743518004472081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9180477766150648, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0313745256657043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.913378272610188, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8140962883295776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34645705852984165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2544913644303186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3252539783381836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6061665375406076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5768146142463847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9792197223519463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38159257540637337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7455938562027487, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0439181751554987, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4345430605473252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734292733345009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6106211448327656, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3393855025096495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10231460702548839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.908785607284289, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.39818756882426576, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8662027536409989, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.217731190548542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1924790670070955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47963355169398963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.644689708824462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6665433430971263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3839678703949803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.45077325408544155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45546886786027224, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.44123815762006346, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.698757404336292, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0313745256657043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7793405708921344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6082778425096951, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6574052403338753, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11434953997766667, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5572211588972921, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4055952405882923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.863528930279269, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.093059362201884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48986248580078284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35904044737567453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9281632631299339, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.863528930279269, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2481307643202666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29005471342337824, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.899528984660315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.093059362201884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34645705852984165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.160304785215819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5963749470040702, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.481170938405477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6228373011808452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9553843640810669, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08548479470841938, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3889065063492273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734292733345009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23297874420167874, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3393855025096495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.2134512302257687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2065598436253262, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13241024301076265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3099022796036912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12024913396116488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4055952405882923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.991847839666684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3314416600412383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3305192236474933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3449086121025979, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.072566860875754, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.667154418083718, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8707131641442085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.930808177093329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3807340871260838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31131665252189905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5107341953699636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7674068158261256, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.029432969898050776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.930906944233701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1350727153689348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7068645732105017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5047460626242977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38354936244190874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734292733345009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49138326604133553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.305734696084667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.913378272610188, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3942399074645781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8389070392570515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.217731190548542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27102773322052076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1663331681177993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38974066197243196, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6189603693881697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.590714872429349, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.667154418083718, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8707131641442085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.930808177093329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2544913644303186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3259659856055225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3252539783381836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6900028378718734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3449543641240715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6703457200405798, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09389077690914839, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.28861125437617724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734292733345009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49138326604133553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3438257938362017, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3779058585597606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47678201696003136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09263440874794715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.217731190548542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47963355169398963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3743277194099233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8278267980029073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3839678703949803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6189603693881697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2426527286409041, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23262914120984285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6059553785405292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.28110406697924395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6082778425096951, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9645828782964441, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8707131641442085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.930808177093329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7331724967696163, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4580994909511121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6297107682220144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1923203703884937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6900028378718734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.029432969898050776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.331664944577386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7262866646360417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9790723021605061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23262914120984285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8722918863214406, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.698757404336292, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49138326604133553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7793405708921344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.913378272610188, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8657562572579838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8463640567815349, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.017102335660435147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3044080047074627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1923203703884937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6103749801525014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.331664944577386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0538131824695627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.698757404336292, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0313745256657043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.093059362201884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07334855853836852, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.044800166850628265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9355340389026248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1900353495855898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8135102466265238, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2688413957764713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.508956692276159, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3076822854863854, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5221897318637427, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.712295061310916, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0505447517911315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771056055304321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6113347077760428, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8619386700255304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3925460380858485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6200172844093035, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8931216272392195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20140314816084234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38354936244190874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18870001000153885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5230849476538834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.109371525686318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6189572775447796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9379024006362411, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9459618004553054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6842878023897709, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8405027925354529, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1430991217842512, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2709421292315003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771056055304321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2504727552582644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9840213382955385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0820369260402827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6144997520377529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38354936244190874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18870001000153885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.109371525686318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.305734696084667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3807340871260838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32154740661880377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7937402549869099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.930906944233701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4055952405882923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8973147791252463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.863528930279269, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22191065461480813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7478052303930927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.158453029780068, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1820991123941365, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49138326604133553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3053471861086188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3942399074645781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8389070392570515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.050728531279885886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.217731190548542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5311969415435771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47963355169398963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.644689708824462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6842878023897709, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3839678703949803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6189603693881697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5108120736396613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0429452875972096, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2944554931875603, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09751662737918254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9645828782964441, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7829172087474856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3621576382122302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8389070392570515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09263440874794715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.217731190548542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6338115771704569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47963355169398963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.644689708824462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8278267980029073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3839678703949803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6189603693881697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.844111131970948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9392271364158487, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.834734429523831, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6059553785405292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2944554931875603, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6082778425096951, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6196307237653713, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.307903618777123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34645705852984165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2544913644303186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3252539783381836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.880001862544707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6365700997057693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0804038125936064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6404725095258041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6909148333685087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4345430605473252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10607008121178829, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734292733345009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16108730003150476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6918403991322118, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2243937718972617, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8707131641442085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6409129370187482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3807340871260838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1923203703884937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6900028378718734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.029432969898050776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.930906944233701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1350727153689348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7475590026996546, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.28861125437617724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07959798741363922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4718878855590732, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6991886503610777, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641215618292751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8619386700255304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1923203703884937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6103749801525014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.029432969898050776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0820369260402827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.331664944577386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5812500072058184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7062165066002825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.698757404336292, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20875608047915348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.305734696084667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4175602240765143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.930808177093329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3807340871260838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35674170609619343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1535915719667762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.867157888939849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8973147791252463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32684741622062075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7409334421979386, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2271522954090019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2108941972868503, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.755692349763618, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1216922588522507, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34645705852984165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.473911216215362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7245921246593034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11554762765782234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8270685909551808, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7775768777899135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02533495398169, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20666658389531634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734292733345009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06064218399134352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.050648735767113, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36316756316202287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5545717128448129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06461866557067542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8278267980029073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3839678703949803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.863528930279269, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23262914120984285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09676196831636219, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6082778425096951, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9645828782964441, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6543634912954454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2544913644303186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5117527890119176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6690092420547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5342846364177473, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0482801705713851, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8278267980029073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9283284616433067, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6189603693881697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.475902310425283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23262914120984285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6059553785405292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3767122107825829, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6110435026696115, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.752817168924792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3611582927719006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4580994909511121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7956315649502133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.062645397443091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3687667206047394, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9341404166914291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.075895232447291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.985040358350948, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8973147791252463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.018498307480096454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.010761448993986955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5544318646557912, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49138326604133553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0656421169348893, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5198449073691213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3610340680313306, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1240351762003042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.392314104253863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5107341953699636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6900028378718734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.029432969898050776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.930906944233701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6019961006115784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25798245011413284, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3889065063492273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734292733345009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1428916075293163, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9536984279051743, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.931596523683934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.059611189529352016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20771117134273465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9426078860062141, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4755701918083976, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.345260960959893, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38354936244190874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18870001000153885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24372515891225385, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.093059362201884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1240351762003042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.160304785215819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.40740856425935285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6770235616249994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6019961006115784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1721148704525487, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8688646304769525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641215618292751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3405291153769145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2513774517819978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5622893398212181, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8619386700255304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9840213382955385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7140042474782369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3262220654657162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38354936244190874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12195302910355633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3482246122359447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42921193227238896, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14717261224364986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6536577838307998, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4464586187480926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1722794664347997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.523924694305099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.825931744176734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6842878023897709, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.863528930279269, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2195292966115565, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0546045891578457, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05934579909670995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2544913644303186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25388113366982634, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3252539783381836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7666210334424777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5411120179938542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7748328653435699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.232511087599966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5491448983183347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8795783612899839, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23547688158568564, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17436136492857662, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19187189200914284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.093059362201884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771056055304321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09969793527227966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8962163664474665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0205429219642397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6661577342928204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6900028378718734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6586154090359551, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0820369260402827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2527986188553044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6790521187203762, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.018498307480096454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.804703732620804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18870001000153885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49138326604133553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.305734696084667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30925621047260865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1269246954482188, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1240351762003042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3942399074645781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.160304785215819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14745309621450264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11077899915008138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8087232319148023, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0019521336741535125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3597604766379066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6019961006115784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8688646304769525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17519340816271067, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.667154418083718, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8707131641442085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.930808177093329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3807340871260838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20695491674535266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5107341953699636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6900028378718734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.029432969898050776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.104301838464657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1350727153689348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8973147791252463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.018498307480096454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.28149500947242906, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734292733345009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3888592108286208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.913378272610188, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641215618292751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4144382588126513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879039051186005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6541692229278366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8718518483193956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.742142789049704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3262220654657162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7322064645776579, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18870001000153885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.109371525686318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.706625560192389, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6902068932585435, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.010832294609655568, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8017823014408385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5053082096945978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4055952405882923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6333106500916005, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07334194136456706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.093059362201884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4409868257282647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3807340871260838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35949997137661094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.217731190548542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47963355169398963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2180607218368165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7856353446539335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8973147791252463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3611066654884207, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23262914120984285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11875906324464969, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9645828782964441, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8902362848188321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.930808177093329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.65461467666224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4202801487989416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6900028378718734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9807265244693668, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.4238539259820655, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.018498307480096454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2368122281548644, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5120757628634591, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.093059362201884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.304838327761157, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.641215618292751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3469326367816526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4233199763776805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15086515423273356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.91039651127741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3237071245261993, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3700987330512757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6591947552405137, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.863528930279269, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23262914120984285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9705695294148073, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6276577807109553, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3310302605962868, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34645705852984165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3252539783381836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13951909946794083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7332090104318509, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6819956566348577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6842878023897709, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3314416600412383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7202683531754993, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734292733345009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7382658079196296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.667154418083718, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7278974721616358, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3942399074645781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6786564471460588, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8207843020626767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9678367682418654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.335676045474783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47963355169398963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.644689708824462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8278267980029073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3314416600412383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5916052139508443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1645843331747212, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2933687795836949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6059553785405292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3773283935470406, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4679229855751394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1679622367143926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35410222234568345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2544913644303186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3252539783381836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5518770167106956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0493664125860875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4055952405882923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.046269078565142, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8434976505176062, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8699077736074861, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3942399074645781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0056475173492085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5269538156654492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7785330694292762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47131638002521425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5433983784162739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0552621726032383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6842878023897709, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7071603615612694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3314416600412383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03976702757868994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4789985578027126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08592609005431717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5658575462848551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7557319847494777, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.053131576624222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.667154418083718, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5307328712355515, enabled: true}
species:
  - id: 31
    best_fitness: 0.29604008479087407
    last_improved: 82
    created: 16
    members: [9900, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9921, 9922, 9923, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9938, 9939, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9996, 9997, 9998, 9999]
    representative:
      id: 9855
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.43330073022655524, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5685490937881454, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3807340871260838, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.07040525151543331, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.91039651127741, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8130131571361854, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.6217299467374797, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8398926221897616, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.6964296460320103, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3262220654657162, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.3839678703949803, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3737900132226011, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7321001462671493, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9205399267295684, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7653528667493164, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.698757404336292, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6059553785405292, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.5024400405556495, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6082778425096951, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9645828782964441, enabled: true}
  - id: 202
    best_fitness: 3.2292388608481846e-32
    last_improved: 96
    created: 95
    members: [9937, 9940, 9950, 9962, 9986]
    representative:
      id: 9862
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.2926490929331294, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.12413178663529606, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.9544564640597502, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6523804342196398, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.6849329750904516, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.3252539783381836, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5376591724948199, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.009171254640184978, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6178864026007664, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3262220654657162, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.679379273874751, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3737900132226011, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.49721048227722975, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.06097268095684501, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9011222636183341, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.15551460551019847, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7234101937147217, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.725766002240902, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5300684600256051, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5788113767797424, enabled: true}
  - id: 203
    best_fitness: 0
    last_improved: 95
    created: 95
    members: [9901, 9924]
    representative:
      id: 9886
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.09628534515834802, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2544913644303186, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7288759090123569, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6061665375406076, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9739412227485486, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.4880134545307584, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.4345430605473252, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.044117619805663, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.3123209910629035, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
  - id: 204
    best_fitness: 6.775504880539848e-122
    last_improved: 96
    created: 95
    members: [9995]
    representative:
      id: 9860
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8174978858086979, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7764489972822208, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.160304785215819, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.0233915828901525, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.376100703398371, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6061665375406076, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7412123346899867, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8930237635466709, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.331664944577386, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7787754811101819, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6189603693881697, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5376383075715575, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.06097268095684501, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9011222636183341, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8957406697777666, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.0313745256657043, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.6652488302249138, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
  - id: 205
    best_fitness: 0
    last_improved: 95
    created: 95
    members: [9920]
    representative:
      id: 9804
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.1240351762003042, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.907202359535731, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0548083692682084, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.18505216330959895, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5619218050860634, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.846612299969028, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5985981942812966, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5105603862571886, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8930237635466709, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7618650596194035, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.7565633642182992, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6019961006115784, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3268950541251936, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.06097268095684501, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9011222636183341, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.012281187573552, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.2789214938382796, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.2933325152999964, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.3340529077187686, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.15264540949128153, enabled: true}
champion:
  fitness: 0.29604008479087407
  generation: 82
  genome:
    id: 8202
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34645705852984165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2544913644303186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3252539783381836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6061665375406076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7748328653435699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4345430605473252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734292733345009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3393855025096495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
history:
  - [0, 3.2843672054578434e-239, 3.2843672054578436e-241, 0, 0, 59, 3, 6, 20, 0]
  - [1, 3.0587607700795415e-37, 3.058760770079542e-39, 3.043428539343714e-38, 0, 199, 5, 6, 20, 0]
  - [2, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.129288377512456e-17, 0, 264, 6, 6, 20, 0]
  - [3, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.129288377512456e-17, 0, 334, 5, 6, 20, 0]
  - [4, 4.1500909695103754e-16, 4.1500909695103755e-18, 4.1292883775124566e-17, 0, 400, 6, 6, 20, 0]
  - [5, 0.0013124857623682137, 1.312520785513932e-05, 0.00013059064934067163, 0, 537, 8, 6, 20, 0]
  - [6, 0.0013124857623682137, 1.312485762368214e-05, 0.00013059068449376764, 0, 600, 3, 6, 20, 0]
  - [7, 0.0013124857623682137, 1.312485762519761e-05, 0.00013059068449361544, 0, 700, 1, 6, 20, 0]
  - [8, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 800, 2, 6, 20, 0]
  - [9, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 900, 5, 6, 20, 0]
  - [10, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 1000, 3, 6, 20, 0]
  - [11, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 1100, 6, 6, 20, 0]
  - [12, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 1200, 9, 6, 20, 0]
  - [13, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 1300, 2, 6, 20.01, 0.01]
  - [14, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 1400, 4, 6, 20.01, 0.01]
  - [15, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 1500, 4, 6, 20, 0]
  - [16, 0.0013124857623682137, 1.3124857623699012e-05, 0.00013059068449376588, 0, 1600, 8, 6, 20, 0]
  - [17, 0.0013124857623682137, 1.3124857623699012e-05, 0.00013059068449376588, 0, 1700, 7, 6, 20, 0]
  - [18, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 1800, 2, 6, 20, 0]
  - [19, 0.0013124857623682137, 2.6249715247364275e-05, 0.0001837480067315497, 0, 1900, 9, 6, 20, 0]
  - [20, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 2000, 8, 6, 20.01, 0.01]
  - [21, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 2100, 5, 6, 20, 0]
  - [22, 0.0013124857623682137, 1.3124857623682137e-05, 0.00013059068449376764, 0, 2200, 5, 6, 20, 0]
  - [23, 0.0419987555707784, 0.00043311241333146615, 0.004179544774388985, 0, 2361, 4, 6, 20, 0]
  - [24, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 2400, 8, 6, 20, 0]
  - [25, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 2500, 7, 6, 20, 0]
  - [26, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 2600, 6, 6, 20, 0]
  - [27, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 2700, 3, 6, 20, 0]
  - [28, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 2800, 5, 6, 20, 0]
  - [29, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 2900, 5, 6, 20, 0]
  - [30, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 3000, 4, 6, 20, 0]
  - [31, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 3100, 7, 6, 20.01, 0.01]
  - [32, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 3200, 11, 6, 20, 0]
  - [33, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 3300, 8, 6, 20, 0]
  - [34, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 3400, 9, 6, 20, 0]
  - [35, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 3500, 6, 6, 20, 0]
  - [36, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 3600, 6, 6, 20.01, 0.01]
  - [37, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 3700, 2, 6, 20, 0]
  - [38, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 3800, 6, 6, 20, 0]
  - [39, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 3900, 8, 6, 20, 0]
  - [40, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 4000, 8, 6, 20, 0]
  - [41, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 4100, 2, 6, 20, 0]
  - [42, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 4200, 6, 6, 20, 0]
  - [43, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 4300, 4, 6, 20, 0]
  - [44, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 4400, 5, 6, 20, 0]
  - [45, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 4500, 4, 6, 20, 0]
  - [46, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 4600, 7, 6, 20, 0]
  - [47, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 4700, 8, 6, 20, 0]
  - [48, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 4800, 5, 6, 20, 0]
  - [49, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 4900, 8, 6, 20, 0]
  - [50, 0.0419987555707784, 0.0004199878808222296, 0.004178823384029637, 0, 5000, 10, 6, 20.01, 0.01]
  - [51, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 5100, 10, 6, 20, 0]
  - [52, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 5200, 11, 6, 20, 0]
  - [53, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 5300, 8, 6, 20.01, 0.01]
  - [54, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 5400, 7, 6, 20, 0]
  - [55, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 5500, 10, 6, 20, 0]
  - [56, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 5600, 7, 6, 20, 0]
  - [57, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 5700, 5, 6, 20, 0]
  - [58, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 5800, 6, 6, 20, 0]
  - [59, 0.0419987555707784, 0.000839975111415568, 0.005879825779908979, 0, 5900, 9, 6, 20, 0]
  - [60, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 6000, 7, 6, 20, 0]
  - [61, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 6100, 3, 6, 20, 0]
  - [62, 0.0419987555707784, 0.000839975111415568, 0.005879825779908979, 0, 6200, 2, 6, 20, 0]
  - [63, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 6300, 4, 6, 20, 0]
  - [64, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 6400, 8, 6, 20, 0]
  - [65, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 6500, 8, 6, 20, 0]
  - [66, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 6600, 2, 6, 20, 0]
  - [67, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 6700, 5, 6, 20, 0]
  - [68, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 6800, 6, 6, 20.01, 0.01]
  - [69, 0.0419987555707784, 0.000419987555707784, 0.004178823416703611, 0, 6900, 8, 6, 20, 0]
  - [70, 0.045903732349181395, 0.0008790248791995981, 0.006159366557734714, 0, 7096, 12, 6, 20, 0]
  - [71, 0.045903732349181395, 0.00045903732349181393, 0.004567363700374037, 0, 7100, 9, 6, 20, 0]
  - [72, 0.045903732349181395, 0.00045903732349181393, 0.004567363700374037, 0, 7200, 6, 6, 20, 0]
  - [73, 0.045903732349181395, 0.00045903732349181393, 0.004567363700374037, 0, 7300, 9, 6, 20, 0]
  - [74, 0.045903732349181395, 0.00045903732349181393, 0.004567363700374037, 0, 7400, 2, 6, 20.01, 0.01]
  - [75, 0.045903732349181395, 0.00045903732349181393, 0.004567363700374037, 0, 7500, 5, 6, 20.01, 0.01]
  - [76, 0.045903732349181395, 0.00045903732349181393, 0.004567363700374037, 0, 7600, 8, 6, 20, 0]
  - [77, 0.045903732349181395, 0.00045903732349181393, 0.004567363700374037, 0, 7700, 6, 6, 20, 0]
  - [78, 0.045903732349181395, 0.00045903732349181393, 0.004567363700374037, 0, 7800, 6, 6, 20, 0]
  - [79, 0.045903732349181395, 0.00045903732349186164, 0.004567363700374027, 0, 7900, 7, 6, 20, 0]
  - [80, 0.045903732349181395, 0.00045903732349181393, 0.004567363700374037, 0, 8000, 7, 6, 20.01, 0.01]
  - [81, 0.045903732349181395, 0.00045903732349181393, 0.004567363700374037, 0, 8100, 4, 6, 20, 0]
  - [82, 0.29604008479087407, 0.0034194381714005547, 0.02976199400338794, 0, 8202, 2, 6, 20, 0]
  - [83, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 8300, 4, 6, 20, 0]
  - [84, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 8400, 2, 6, 20, 0]
  - [85, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 8500, 4, 6, 20, 0]
  - [86, 0.29604008479087407, 0.002960401088860531, 0.02945561650047344, 0, 8600, 10, 6, 20, 0]
  - [87, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 8700, 6, 6, 20, 0]
  - [88, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 8800, 8, 6, 20, 0]
  - [89, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 8900, 6, 6, 20, 0]
  - [90, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 9000, 7, 6, 20, 0]
  - [91, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 9100, 6, 6, 20, 0]
  - [92, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 9200, 7, 6, 20, 0]
  - [93, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 9300, 3, 6, 20, 0]
  - [94, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 9400, 1, 6, 20, 0]
  - [95, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 9500, 6, 6, 20, 0]
  - [96, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 9600, 9, 6, 20, 0]
  - [97, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 9700, 7, 6, 20, 0]
  - [98, 0.29604008479087407, 0.002960400847908741, 0.029455616524689768, 0, 9800, 9, 6, 20, 0]
# checksum fnv1a64 ca6c10fa4882a943
