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

rng: 5194934189519031970 18051817222419662828 16049334559755801802 9785751086129260136 9889469036858971902 12148802615777583784 1129703779489578592 7047242968279737484 14812792899596884510 9926677588386621104 7166519372498710541 9375388774460372646 11576941663714688239 11564954250113574408 2174874643900247267 1585123690903325100 14916472132522289383 11747599582987240866 10477589933686459276 1819123863968914239 229884861754030261 3846681684154307281 13790931028602236059 10971122752916603393 1761666884068334641 6509000505875035659 12273617073877152375 17798017426529107812 3484709580959562649 11195760975089443244 3160393258771639649 1382548108670893088 13531021235199229311 5814341615641967161 9335735374870266099 17593281998793683587 3103208135010671098 6398949119761693736 13680649129348311787 13985503347307188295 3358968199012199963 7282062478327565059 453118806513850831 13982670410981577261 7546584798129078569 600725872707093536 9881708912026468473 15021816862848804248 2390244509590153163 15425612860033375157 2661972199148527232 12468308387513078 16651587886244196016 14796959342951123256 8595927410203145032 14266005338573055665 8308678895378596549 12921160471845121170 1182294795439893721 5348812353747422960 17806704625978919718 1902477599712674040 8457063495979377364 7798594781312895289 2386182781850530290 15427642185966481448 16473979150466386136 1321848728706428614 3897208473908242875 10709735384252879338 924497892587334753 6389954320521857890 12511881185356637572 10784506885821510870 16169351297105899866 9082224434108569620 3258888969305284541 2549811369838459433 1263630778486209333 4721401282382537788 2902189747464421486 9862204075392249364 2441001477701842664 14817496347225021312 14883450881014944815 17026829194445075035 2512117805359215625 6246755518233610396 1055962910155822412 16090228118836616569 15225392968679768726 10168686597813640853 8176778906361951422 4847180296239056348 13284138171837031859 4285311404926524860 13907616787112345420 18146551164928493671 4902589409856729548 10452710565314568279 13134313174649954799 6562165431519041285 12354811382202231714 3654812117327357223 18330896666629407544 5140969711123522661 2839501668733399466 2493420274985911474 16686442477027061206 1375354978513569053 12456083153353622710 11654114999137713331 9701219239597670211 5122435304726262867 12538558688404904494 7417190113134562561 15199126594625808877 1235291841385554701 13521436048099158290 5690188833776419320 251740114732941258 1518904099512427636 7032222760696294887 17509467825333251561 8366319534246364352 3651816077685463085 10432017293921440715 85049323768894146 18076918281529567783 2268164616647586212 3005300582338518505 14709824415973984838 3704609893203987817 9407040993004906798 17720372254162666648 17344215166933493661 12724693977576606520 13430088305186911907 4658743928838257238 9989082362566259744 13899360581370784577 16567069553400677672 5578505647766069422 14371357786271996185 17752948112883748101 3632912951439208470 6009327739701408933 2165087151306388227 9232967036782907894 16262537688646904755 12746942449183324676 4825355625218921683 870955896034501283 119004244495927201 15420713507944289319 4735597404477512642 12946201474019072905 18129822199449389190 12043993886297872436 7887998957851979381 7689788017253590722 2724630155697161567 6065204368714527829 1738648462140832297 235538444129878853 6401256700101230307 17335013495754398523 11600104045098817969 5741988202301370280 4671975194257532932 599399820003969653 17695838085974132640 10286107478692894883 12689720686490343432 10220803737615115216 11174583258907992860 15613256005423020681 8294382691365848327 10526910044380779404 18275862703764886188 579240534828083594 6919399037128320778 1621135486849815489 16295757778575078085 14494946824087594030 4809456327783730834 4964649397769403160 8024288071036618408 9336728156195105075 16090212698297368796 5314622368808638241 3618363986739015677 17397963727538153071 14470593763556568115 8757927250772865890 4968101560415716264 16634536969285320083 11814559215381164397 12053721946678882908 4668739341423050949 8257195356856213465 1578520031749282439 8262708523597946619 2563384040515209498 13496557271632158437 8750675023410673970 9245566117659121041 17977697662205370732 13666138942500052220 13084168447379528183 2173647138348108549 5117642394388425727 7806588412525853978 13154128054040015851 6254821196275867714 15543503484668879612 15186322504968320670 284799347952691443 15655303241463686052 241242355379202538 16318921027407047149 9883246462552150815 9121460881969425412 17535758280995464812 13092401491158774158 1497878002773651865 13192747958771939853 511472406450866421 17581244597695962822 16374683490664453877 8767268406331823209 4834331618718124208 10675573588579251063 17552940555280233896 14933640180118365690 175021237388389144 15412914314076414756 1085130337168365557 10138299339571238412 5401444839662323395 7964307106512561736 11309171838326292387 12076538528493035973 12904558940725187526 7830004056595035423 7442446261246354993 14299018571004363970 10731988890352900383 10082608905851002007 13181246155161500649 17586880930715828929 17154912767965761922 7020925379307236965 10090592169929115119 17380013964368918011 17673122383063164351 15082532025725367590 9880111997141526556 3576233547614302615 6774065822316307290 1000058977771913417 7619063294664299143 6424728927809700980 3689546536582950097 13620404720810594819 2091816077938694037 15257812019734465694 7507863436032213019 1754879365868421186 2696888063236435431 7558045882346871665 17634807740191509798 5719788695283692023 3648619105881451988 11514865944283978984 13212713688250118910 2028588320328821706 8984193357946434733 798099807211971618 14347793191837335878 11144222016493921165 17922688059524774380 17140513247518627616 15769269135079372623 15993950752271188220 13389302869998035929 10825115110109186629 13016449127903541326 6868430195380132308 16442301313111089484 14827818617502632023 19647479842139007 2374726701119391719 610207064360137204 15966823028484588491 4285180603619796472 10415948140703111577 14858022032069584005 7589695479297352174 7750781082040531997 3919083875258611463 8988555390363595482 17495130690113535337 12234065264874024317 17916812347126511079 3937238059588866195 13213364525924866705 5925338316426090416 16401031519524014287 11690416216205969264 17034635664045947841 2268748519404534931 38
next_genome_id: 10100
next_species_id: 220
threshold: 6
innovations:
  next_node: 16
  next_innovation: 34
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [0, 11, 24], [0, 14, 30], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 12, 26], [1, 13, 28], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 15, 32], [9, 5, 21], [10, 8, 23], [11, 7, 25], [12, 7, 27], [13, 5, 29], [14, 5, 31], [15, 8, 33]]
  splits: [[0, 5, 14], [0, 7, 11], [0, 8, 10], [1, 5, 13], [1, 7, 12], [2, 5, 9], [4, 8, 15]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5572391477861107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.339958230974536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5253847626128285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5811517881409227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04530810169533672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9871712759730267, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: false}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12784591563991876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3884284119640835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7515116060785905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45365812763647567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3097650457317018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5448576014144921, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8637269426282286, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3267637434665702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7096276237647726, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: false}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.070202524954154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2904147669975288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04474024414602318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6020078283589955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.46651183593896217, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.030430971176626853, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29113540736382393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3990362796982122, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0894273192362307, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5533789879395759, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0679561878091553, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2555255101777032, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.876430873062201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9617884900025417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4130066087966338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7079330577329976, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39558456926190055, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8141178234478722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5631513780401024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9941213645828243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6844485296189361, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1242665348908112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38952472402988814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4192227459674163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4036775234453893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4208792922387825, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8669521339304096, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: false}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.235628890546048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17188197759176765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0457373003644048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04505442791612002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9273960879307659, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1262359026340305, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.27122252766104216, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5773177976880106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18020112903548546, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.989929252346192, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13686704518930992, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1930322139858476, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16729831036530896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7374520559240714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9017428508685954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38047798296808466, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.039630317787336056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1268326240909374, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7600672122915022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12512992632286357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4266407750993201, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7562200501340894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5163952260162689, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4922604598962843, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9132425190963231, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4724234011261552, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8321893444922343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.030021664820857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4373530814653571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.974253091845297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23243845837951743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04474024414602318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.382217147777927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.057685810005857846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6454092411111833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.152196026224289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7790204293754117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2510976082726133, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9095891570454459, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45365812763647567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5183689768457844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.023610132449146, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04474024414602318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3816268748175422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7589851718638786, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29027128415036046, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.128441476944617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6031212751775263, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9749970820250264, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9617884900025417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24544421783107395, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04474024414602318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.47035478160208766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26033035189275183, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: false}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4074261792901194, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47086355180154604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6056229930583411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7439117292502861, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.409345330589099, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2606986055446514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.492703449296064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5603414774160534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.509867941435421, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5920358417125079, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5084554688510816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06348058520450636, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: false}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7382534707657579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9074302798756211, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.058428617298667274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6328828684696808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7416586452537095, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7425896756180729, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08034143182411135, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6789818146060734, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4338931981859115, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7108148223542101, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5929460821239569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20328200981855457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.680503451385896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2993273868365911, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4224280774192577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49580377339455234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12192300973773804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.541084797124853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7168721858418818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8291853536725834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8312338354351196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8603018382223933, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04474024414602318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7758107032569117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.022357771601338117, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6498773550815768, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3587355731488688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.026751650894002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5479180194093405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1681952216055693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6339215414055525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10409411265498915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8104620887308175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9573350165580148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04474024414602318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.839584243806744, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6572697805360126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.018864236406877, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.29057185511389383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4411266462208974, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7068609279939639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46113564285299996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9494911725248683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8865271877038268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8693111787662181, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1532867900308149, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6539105304772452, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.514219184827148, enabled: false}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.797978266518147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.39189657007890966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8855262945357736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38811945032656747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.41894029724766546, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7323473273127306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.427597544109926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.022507266996871778, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0145697086368421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16224062263248987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9617884900025417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1953121534846765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4686475199597018, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4312240523032092, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.31542407989506693, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: false}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8441876031167332, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.041223727578913044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.513718086963286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9898386585344152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6452704099808346, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4208697930229452, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04474024414602318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7131308042988787, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3338237136666657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7821147776789596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9292130238496783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04474024414602318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34595489154205383, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6501275143068659, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3778549427785156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6784222990300577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04474024414602318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4523092774888453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.376524156282608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0271511859143305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6852147233146841, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3810633855794685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45365812763647567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2889440692307956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8679521337019773, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04474024414602318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9304863203472011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8043040046340404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1629486872623813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2787928661072128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45365812763647567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3133525219895223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7951782615919841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.042147928643227, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8941845460586907, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19558626297970338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5057398830551161, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6925364465268913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5658398187085418, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6558614362972138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3364131020546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41594496847113704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: false}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0549188487885317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45365812763647567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9617884900025417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2320506402931364, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.013019418406924, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4445934918508781, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08038778798533297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: false}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36965864684816974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5384874012640763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04474024414602318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0486130226125823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.405551897742927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25715689240278705, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1024452038907604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.068858339543437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2122842165513587, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.023616801597224124, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1763088369609296, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.880930294494002, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: false}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45365812763647567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9893744846098879, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3681845745871955, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8089774799934698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.399529516291769, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4910178691472715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9639758845892028, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3821275901077546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0419501107791693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4766042763051632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8565438791215534, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2166540111851798, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9358455237833632, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8123242808948702, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03745947152356699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04101267826431654, enabled: false}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1040381680464495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8744499543304818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05659132218847773, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.984149196456273, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.41966073696076145, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3539445495261195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45365812763647567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9617884900025417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4363335306992036, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4810709279705971, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7102485663797149, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: false}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5598346669864493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.551486554242019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.44718503965672296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9617884900025417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7462613381401664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.529473623471265, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4241141578662866, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29149626268172524, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: false}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4538598935726779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20874469327497802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.617277594626816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8016342812837585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.327090361676114, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04922117388220221, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.022414447524794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1878188186185914, enabled: false}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6886286208649006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8756483762544909, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18626283056310905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7213516698087228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.01391396684028301, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.797453847430567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45365812763647567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6576078475231791, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9617884900025417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.941584280576309, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.32086648163582265, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.839619811957649, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: false}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.48252458323480596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4539295010374387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4927598625093889, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9400048452218164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04474024414602318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5917301629163054, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3856213649825091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.848558113121266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7663608391389484, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.54935175591065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0774861493092311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3552397716717333, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33826899492037865, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45365812763647567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29740660180574463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8105427197528416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46979661381284443, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9617884900025417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7902763102905623, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.762129096788369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7107787930915608, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: false}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45365812763647567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47321655558151837, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8245118679377109, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: false}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1477929648778362, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45365812763647567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9009029579217357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9617884900025417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10466319727193096, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.13109825002891018, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5282447392033423, enabled: false}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28938170824705933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3163564594368113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04474024414602318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4166905085591504, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19264144715544584, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.13859789203481, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14389544843871893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35353981096146936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3213924089697502, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2936898567219357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47629175576504307, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3180417349266031, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9034300319737354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7967857572415353, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14986896502079983, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45365812763647567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.608060952494808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0754725881702296, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5794208563153036, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.40010820041087836, enabled: false}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6439872720081932, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1753434636983546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.258548848834819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5636809674431513, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7981741048716386, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: false}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2420492407912613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05720435379720845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9617884900025417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7972578183888968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4796183858105114, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7518588631302603, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04474024414602318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.077740838746118, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2370436373257105, enabled: false}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.509068575811666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6999186804059414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.009783050893843848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3953450077522804, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6288169256479328, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6710033513183529, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8505349906124331, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0172976783332355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5272727616179631, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3006170871566878, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8157331916158224, enabled: false}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18704155203772588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9617884900025417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2925337368374614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2080370476561102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9794613390136513, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10048807541308116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: false}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9489494119087334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2820096049055563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.024231833048114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7862135247241944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5070801102009237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0733297304244498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1709961639282773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8218665823792322, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: false}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45365812763647567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5020024405356676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5645601207807507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: false}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5310762980552021, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45365812763647567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8587210728289694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8800604735597586, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9343341649059307, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.893469618261114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: false}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45365812763647567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28223783019664483, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5081423357625756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6745082695240872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: false}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3412033787562163, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0517982208112628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9617884900025417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.645648069070692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3149795086712487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1350987335129827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6284231650675485, enabled: false}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45365812763647567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9617884900025417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6061102526007739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0215018170926933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4899214430215308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0863407631839106, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12764240117379666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22563785336406494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40685405594360924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3655572459710851, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7653485633103974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7876110680028654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6232763870169321, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9854668325795941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4461557963888554, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6137515267633211, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45365812763647567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6757338596123899, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5099625711507456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2020797885690602, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3463553737171117, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2845420946375337, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7841373873558486, enabled: false}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2471712817616324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14536314789233984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44161632608179135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.15077163256491044, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41401464697262347, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5724420872298974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18556358205225354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09631677663882174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4518081159457807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2732361013615914, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.348600194069042, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3815775871613176, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027072715295419103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3488377600297325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9780846484112806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4910109181314615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9617884900025417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23629067315909968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.230796975379698, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.033345268194128586, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4669115204963783, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3078348980288679, enabled: false}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6890427122567964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.619110048825919, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3515373623444247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3374539649989259, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5175512747937809, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2324309035233052, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0283103538762457, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5711296659038603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7089283377924626, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0585794923721403, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0592918310551658, enabled: false}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5988167524867305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5643581732458557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46643946946248604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7764041686468824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7253402644747307, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09509038443332929, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1363073691769814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8900041715547853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46669590830906643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9172180862117905, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.505634334788455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19177084647380696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2077681888382155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7737095782536355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231525647731138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9277461671847391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4781632198854305, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6542541319387618, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1190571982275197, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.465039972002094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5693710464645043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.164561929152004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09811543826972347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6812384045954836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9521393693884811, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8774800051807627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5595618232311979, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8471792032192633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09473539066947045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4405356895005252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.695638378762647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4749187971557332, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04474024414602318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37072621309334886, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8228285606550235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5082013292238776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9617884900025417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.913617483810602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9899261189760116, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9850882671902754, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6225149425926011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.205383313220662, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8065551057951996, enabled: false}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6257662939517092, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45365812763647567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1352815580898947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9617884900025417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9457175148083219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9100138910721702, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8540167416835343, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7431202247220274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3351282137895844, enabled: false}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5002992801399557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45365812763647567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5511816155630309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5758746605988079, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7056220506854823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.030835327843358545, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7594662251671636, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8337433685807873, enabled: false}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.919323125287323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5413417986777114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04474024414602318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.033387338750052065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8971638449308226, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.30390344931023694, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29636722441682584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.765129974200629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42575829186270897, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21752151389426527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8853417830953088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.522684937292133, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31216740493804934, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.28495640893266905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8162000222690726, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04474024414602318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4566758676844587, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6826461923461016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.438861051518702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29448524722184194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5225545591012668, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.133182669644728, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4624017221642904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3582131662932317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04474024414602318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.030048978785297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1650497892075282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3100735986031422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45365812763647567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43721366876270007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1374855638261678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24061343001377933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4137336601478629, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0343846196393973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9746666107739541, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.28352710829454103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0002478376776214, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: false}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5681521717828362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.662745767186007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5910728672179097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9039374291740858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7898458361865757, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20953368301606345, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.501617767065312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.932922764904582, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1851872733670954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2613686174409966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45365812763647567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48723282268694645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5555399360030262, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16395477626875887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0693850290913707, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1053216296586283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7759173615480263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9361931765634945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14106574925503756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5324851651530909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44238429455095185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8835393669130862, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5947506929216362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9001842207942854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.450374445771354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3449447965983438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1443771894499618, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8089506475134753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.31470080176386483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.077955618699825, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5690690817411452, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03983894958272982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.22204826860203533, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6934749991729374, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27323434069579566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.833449584124986, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.846962143235642, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2538203454941682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46584939213109555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8800810840976049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8166726063158175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5468375411250015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35380600402231077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3688842362903237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5143436541126644, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7019312885024593, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3609020708389872, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6509405477962327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3732703644399539, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.643973894930432, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7155301953864388, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.384025190227539, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5748386298722106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29411462052439785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6070662640947557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.480632548519207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3789709092404724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8564081270781126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5028178236682757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7547528309126766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15094645895315884, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: false}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5262788990919192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6792986676663033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24230402326484266, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.974520741702262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.005805203630605795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409104998933626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8489966486483866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04474024414602318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3269918163057657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04889239013530555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7450092436847358, enabled: false}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.830930216679233, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3278769390213818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7707010712567764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.36850337850872283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.02046515073372089, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6073422520862788, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2651775881955294, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5959534452873647, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1015351228975534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8103428311064604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0071120969524798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9617884900025417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6770339636388034, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6274503324011891, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6967162645146445, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35527009169195994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7171762585471542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1373894689165587, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8822051039357162, enabled: false}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.186221643788384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6536819822499318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45524917643731233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7018981532432476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7506946426171573, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5394707171366864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9536368924872831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4382079675581454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6442825614512393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1193882234311725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6720443572374835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2957436953598918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0803580497408759, enabled: false}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4819474363481293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.473321464831086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3053969196338884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08041775844009136, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4016424196432633, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.21873729203239117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6258405525243389, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0724777152487708, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2829171210811148, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0132212704628072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6847271275327791, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6006158475203156, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7995973742381365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29072522453841465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
species:
  - id: 0
    best_fitness: 0.4468452684023243
    last_improved: 41
    created: 0
    members: [10000, 10004, 10005, 10007, 10008, 10009, 10010, 10011, 10012, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10023, 10025, 10026, 10027, 10028, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10042, 10043, 10044, 10045, 10046, 10047, 10049, 10050, 10051, 10052, 10054, 10057, 10059, 10060, 10061, 10062, 10063, 10065, 10066, 10069, 10070, 10071, 10072, 10073, 10077, 10078, 10079, 10080, 10082, 10083, 10084, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10095, 10096, 10098, 10099]
    representative:
      id: 9972
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.3787525041950101, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.711886105639835, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3160067047475116, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.27295571469304847, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7422544184319328, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0294228875433173, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.992504424619042, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8373398302157743, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.3271062572057284, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.770869683602313, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6811902628116531, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9915777256812912, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.103420281811834, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.14809448854563917, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.2503933667374993, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5433413736186662, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.11380166060151153, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6307143458815582, enabled: true}
  - id: 183
    best_fitness: 0.4468452684023243
    last_improved: 99
    created: 86
    members: [10001, 10002, 10003, 10006, 10013, 10022, 10024, 10029, 10041, 10048, 10053, 10055, 10056, 10058, 10064, 10068, 10075, 10076, 10081, 10085, 10093, 10094, 10097]
    representative:
      id: 9921
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7299034093060981, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.2668619048882811, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.595083564311666, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.020515197588901413, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.1188848200086412, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.04474024414602318, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9152538481027949, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.027505027119804, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
  - id: 216
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10067, 10074]
    representative:
      id: 9937
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.2994464874334253, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.03576964045525899, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.6555968758548216, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5553843033760619, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.1697586542013632, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.030130088408319045, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.0067015630234595, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.2382488296848249, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.24396276728052768, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.01889707132383467, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.4030627280391919, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9700242867559611, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5679080658458424, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8059060980994388, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6771065844487639, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.4481503754333158, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.24217544566983, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.012958009051766028, enabled: true}
champion:
  fitness: 0.4468452684023243
  generation: 41
  genome:
    id: 4187
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
history:
  - [0, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538415e-05, 0, 47, 3, 6, 20, 0]
  - [1, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 100, 4, 6, 20, 0]
  - [2, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 200, 3, 6, 20, 0]
  - [3, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 300, 4, 6, 20, 0]
  - [4, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 400, 10, 6, 20, 0]
  - [5, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 500, 4, 6, 20, 0]
  - [6, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 600, 2, 6, 20, 0]
  - [7, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 700, 5, 6, 20, 0]
  - [8, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 800, 7, 6, 20.01, 0.01]
  - [9, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 900, 5, 6, 20, 0]
  - [10, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 1000, 4, 6, 20, 0]
  - [11, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 1100, 4, 6, 20, 0]
  - [12, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 1200, 5, 6, 20, 0]
  - [13, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 1300, 4, 6, 20, 0]
  - [14, 0.0009462862927111997, 9.462862927112e-06, 9.415429731538418e-05, 0, 1400, 4, 6, 20, 0]
  - [15, 0.0009462862927111997, 9.46286292870299e-06, 9.415429731522407e-05, 0, 1500, 6, 6, 20, 0]
  - [16, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 1600, 7, 6, 20, 0]
  - [17, 0.0009462862927111997, 9.46286292712017e-06, 9.415429731538311e-05, 0, 1700, 9, 6, 20, 0]
  - [18, 0.0009462862927111997, 1.8925725854223995e-05, 0.00013248008097956808, 0, 1800, 8, 6, 20.01, 0.01]
  - [19, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 1900, 6, 6, 20, 0]
  - [20, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 2000, 2, 6, 20, 0]
  - [21, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 2100, 4, 6, 20, 0]
  - [22, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 2200, 5, 6, 20, 0]
  - [23, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 2300, 5, 6, 20, 0]
  - [24, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 2400, 7, 6, 20, 0]
  - [25, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 2500, 8, 6, 20, 0]
  - [26, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 2600, 7, 6, 20, 0]
  - [27, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 2700, 4, 6, 20, 0]
  - [28, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 2800, 4, 6, 20, 0]
  - [29, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 2900, 9, 6, 20, 0]
  - [30, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 3000, 4, 6, 20, 0]
  - [31, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 3100, 7, 6, 20, 0]
  - [32, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 3200, 7, 6, 20, 0]
  - [33, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 3300, 2, 6, 20, 0]
  - [34, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 3400, 2, 6, 20, 0]
  - [35, 0.0009462862927111997, 9.462862927114932e-06, 9.41542973153836e-05, 0, 3500, 4, 6, 20, 0]
  - [36, 0.0009462862927111997, 9.462862927114932e-06, 9.41542973153836e-05, 0, 3600, 7, 6, 20, 0]
  - [37, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 3700, 6, 6, 20, 0]
  - [38, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 3800, 8, 6, 20, 0]
  - [39, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 3900, 5, 6, 20, 0]
  - [40, 0.0009462862927111997, 9.462862927111998e-06, 9.415429731538418e-05, 0, 4000, 8, 6, 20, 0]
  - [41, 0.4468452684023243, 0.0044779155469503555, 0.04445969147292086, 0, 4187, 9, 6, 20, 0]
  - [42, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 4200, 10, 6, 20, 0]
  - [43, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 4300, 7, 6, 20, 0]
  - [44, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 4400, 9, 6, 20, 0]
  - [45, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 4500, 6, 6, 20, 0]
  - [46, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 4600, 5, 6, 20, 0]
  - [47, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 4700, 2, 6, 20, 0]
  - [48, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 4800, 7, 6, 20, 0]
  - [49, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 4900, 7, 6, 20, 0]
  - [50, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 5000, 4, 6, 20, 0]
  - [51, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 5100, 10, 6, 20, 0]
  - [52, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 5200, 5, 6, 20, 0]
  - [53, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 5300, 10, 6, 20, 0]
  - [54, 0.4468452684023243, 0.0044684526840232455, 0.04446054283908495, 0, 5400, 6, 6, 20, 0]
  - [55, 0.4468452684023243, 0.004468452684023444, 0.04446054283908491, 0, 5500, 8, 6, 20.01, 0.01]
  - [56, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 5600, 3, 6, 20, 0]
  - [57, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 5700, 8, 6, 20, 0]
  - [58, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 5800, 9, 6, 20.01, 0.01]
  - [59, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 5900, 4, 6, 20, 0]
  - [60, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 6000, 6, 6, 20, 0]
  - [61, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 6100, 9, 6, 20, 0]
  - [62, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 6200, 13, 6, 20, 0]
  - [63, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 6300, 4, 6, 20, 0]
  - [64, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 6400, 3, 6, 20, 0]
  - [65, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 6500, 4, 6, 20, 0]
  - [66, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 6600, 1, 6, 20, 0]
  - [67, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 6700, 2, 6, 20, 0]
  - [68, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 6800, 5, 6, 20, 0]
  - [69, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 6900, 7, 6, 20, 0]
  - [70, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 7000, 10, 6, 20, 0]
  - [71, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 7100, 9, 6, 20, 0]
  - [72, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 7200, 10, 6, 20.01, 0.01]
  - [73, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 7300, 10, 6, 20, 0]
  - [74, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 7400, 3, 6, 20, 0]
  - [75, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 7500, 5, 6, 20, 0]
  - [76, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 7600, 10, 6, 20, 0]
  - [77, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 7700, 8, 6, 20, 0]
  - [78, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 7800, 10, 6, 20, 0]
  - [79, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 7900, 6, 6, 20.01, 0.01]
  - [80, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 8000, 10, 6, 20, 0]
  - [81, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 8100, 6, 6, 20, 0]
  - [82, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 8200, 4, 6, 20, 0]
  - [83, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 8300, 7, 6, 20, 0]
  - [84, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 8400, 9, 6, 20, 0]
  - [85, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 8500, 5, 6, 20, 0]
  - [86, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 8600, 3, 6, 20, 0]
  - [87, 0.4468452684023243, 0.008936905368046486, 0.0625583375763253, 0, 8700, 4, 6, 20, 0]
  - [88, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 8800, 5, 6, 20, 0]
  - [89, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 8900, 6, 6, 20.01, 0.01]
  - [90, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 9000, 10, 6, 20, 0]
  - [91, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 9100, 8, 6, 20, 0]
  - [92, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 9200, 12, 6, 20.01, 0.01]
  - [93, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 9300, 10, 6, 20, 0]
  - [94, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 9400, 8, 6, 20, 0]
  - [95, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 9500, 12, 6, 20, 0]
  - [96, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 9600, 7, 6, 20.01, 0.01]
  - [97, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 9700, 5, 6, 20.02, 0.05]
  - [98, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 9800, 5, 6, 20.02, 0.14]
  - [99, 0.4468452684023243, 0.004468452684023243, 0.04446054283908495, 0, 9900, 9, 6, 19.85, 0.05]
# checksum fnv1a64 0af36857ae6c149c
