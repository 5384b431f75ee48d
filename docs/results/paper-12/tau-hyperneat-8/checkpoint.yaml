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

rng: 18380335555500812954 62515671180331501 9246305430583224212 2268027143809878114 9170713124314145478 18319446079535571943 6046673690247756438 8250457662463750796 11894802296843726809 13820079936540500547 7837969667381554158 7467796307037258436 5965604094625150378 9256988188590461274 662348755324729949 7319381712756489550 14787352708639633803 4735894995130128908 3619959007002817258 15160185770733872738 12351464295358210040 15017337971626937863 1782266672165067618 3251378517549787167 16180123934792265218 10745035068605285624 8656190442415360992 2638835437963932971 12875395643848975305 3689593811097799665 13482148829743476999 4684004687802060773 12080960176399938977 5750099353748756833 4930121446338323262 11731041913656803775 9143625229347880667 2467835641600649841 881891199708519147 12239096986122727916 6734820758510088282 10587050416358528521 16634035584110853211 8758302343160344062 2512792322530918177 1925457220084129352 4290836253549373880 15167639710911876306 643310757619890573 15706553466563572654 5265377733621580618 14594281570437418488 7295370927179401198 5181750477859080583 15523584042481761025 490258632523195088 16023598029358282580 15968771600929127728 16520266541917810408 17115262735943665809 6889856569482210753 772805721137618418 13831563646092847116 10309870946865430180 9291945829959229032 16134169767889644520 10890644394854381457 7263540779224699196 16484484866654971912 13904013347284643235 8050664965272333506 2157348639426250838 1003600637566432158 7386977142184105690 10344580373749271685 17040078403591969372 14008211169696055334 769496207280741929 17754310061060417880 1393167413219056910 3888101408539838856 1852721727969041861 3637082492494970358 4735873849474212621 6058999620629936043 7904152768031211099 1938555311720891280 17031378783096223049 3480176715001542903 4959259194161479514 3400217431828355440 5784685716850490180 9028724516871636291 12989205172038037719 1772134936814260985 2535224581241907514 5500904970952158441 4041484130284239520 15779996761337106692 9829861031818586588 10730194368173511711 11317521696301612680 10799425581272760649 11320017072969163820 4128732117995397702 10695146569148059517 15971103194837571060 76259449608256824 17438927297590858371 17594939891007358920 5800300571479793142 8255679495032758163 16512682802450080117 16812542922889211525 2361261740385407756 556158455917838934 14502931699686128612 17774763836472778855 15303230168109563929 13960630111792369780 2431233351688033670 17033995766973061934 7300947743630488615 10518684563190810099 12849218278402249542 10339007808493903614 3347804399935251178 9299602555057790925 2637466125148535839 11172790435748239164 16511149573817253619 2457082118395590886 14478112018631521559 6899013301972813886 5149510109439164769 15204800626702247017 7964704763424304394 15066172161600555344 7033778428349710562 10295146875060020969 2273357685035070657 18380329492412270471 1623684386752740540 15049283875992802978 5218476874901809685 6597136748578072583 6053672197190835801 16786792971510395193 7207313030594639067 3603006732141109208 11972100943133096130 15688119885855879071 11969051115304611930 10517532168321038787 5290748643662584183 8353592996287858536 14049107553587758714 1641527162766409101 17268199726412347116 8548939519764505813 15792031799836001716 16789788903819706597 1580165808292103927 122506937543863003 12303621757257887890 15305955092714654286 8701920905127887720 8571883508731507722 15143401329322111509 3386984255282599791 13503825344896097529 18027005362264184484 3337588372673694804 2335973939871013848 13896203984172883001 9988523201201484333 4098529779797152539 9886954641650192801 12333439512981065254 17863859388821418605 4392147039474243647 9288975096236892016 9943436237447665845 933255800140782390 5357210898424019058 14051666823834463860 1109519590232715433 11075752235308567559 14464797057619223449 2288638154219943137 13322883066643146748 14937450981734575513 4901798788977832255 6402148156864787966 5565838782809664501 10067782370773531671 8941057128612614765 200717327656240743 14551501836656461833 977631436904160009 7826660865416345354 17167495530265879313 8855042042546396362 20008910747765893 6899933837723564404 5937208819797362160 16849941896367367095 16801967194860364116 15241274592274811151 4724760545843298081 405168866478070545 10131628306994199852 8452166352010538778 3214065916010998243 4009265244232426924 16325799554098832531 10660894408082681358 5351511198349217123 1963259815077701396 16443253035135769220 662198493139128851 17822983824583127966 18404142431614719690 11005075413565060092 10725993304940883086 8576950428154991830 18084088281187085856 4667523036883470491 10724556083230166732 9279169971339243402 16748003294532231486 13653716482859394832 11623412730142203087 9512328517518261959 18372566260002757626 17356314020655423838 12794904237363805564 10994000390724760810 14120292588277058869 16581082447398808625 13967097052905619245 6890766966513065135 3941801315039221592 1530135459397873461 3371831030950994373 5219354194523640984 13034639014731667150 2969707552638219229 5985404465489963323 4205380474986811599 1968775414395630144 4433287067043918469 15912640163974037041 11824035196968117286 15031870909926271877 1425492402239323228 4630475954169450546 13536048358284670834 12643541639727368131 5244529051516958465 343981092234765616 18269088102240834556 10953216756339246529 8298323926097886951 6779927078901673807 12269538687945894824 6051584197970060229 5029997882721313644 7622980975245812894 5231850648488653104 14025639938323049740 11267560029514009525 13989399962074135344 10690810001646609402 15862989376161231569 797912444699549367 3068388989684441912 1839749870201254530 1948700551180767630 453340337297843873 3274442221660421419 633161804996529790 13569452509421834875 14211017573788383471 4320573705318339069 13733134371759050652 4877492742102823238 15611200999176301742 11642037170889681076 17324990411766535781 3050537705601503212 2910711474807386119 11214943578403805499 16720681939787040054 3487321254108493736 4409270675377032362 13906401248930721253 11464523578570191782 16707587322138679840 6501128260764581463 1213049686762252210 10696166167112207111 2572110557402068925 4202648976442371339 217479203224578762 14810559135514468569 6596821610123995943 10623355808969760402 11113769612087575209 17333690168706013915 3591487017107608959 4573626288658453029 93
next_genome_id: 10100
next_species_id: 142
threshold: 6
innovations:
  next_node: 10
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 8, 21]]
  splits: [[2, 8, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1298611445772767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4563485370339095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5080511866348103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0774890404358089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6682793701699712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.334699297029278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1045731631425455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3365328322890342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1767067794680233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2093634973952999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1750555276348088, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.361953754371789, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6322333456919789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2447214793247992, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2496694273551438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2091269014603345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2851356220735043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12418205027301024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7289740428584175, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2581395888637583, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1298611445772767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.903408655896855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5080511866348103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.684257459714231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0308843912359156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.676715630522814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0720921344498215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5965771961563419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9012627255240746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2093634973952999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4233022671581804, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.361953754371789, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1417622760009441, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2447214793247992, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8710674629019337, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3878976716766531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5168209650824073, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12418205027301024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18791269078605577, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2581395888637583, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1298611445772767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4563485370339095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5080511866348103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0774890404358089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6682793701699712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.334699297029278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7926401821531983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3365328322890342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1767067794680233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2093634973952999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1750555276348088, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.361953754371789, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18855212896436074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2447214793247992, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2496694273551438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2091269014603345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2851356220735043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12418205027301024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7289740428584175, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2581395888637583, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1298611445772767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6052698633378653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5080511866348103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0774890404358089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6682793701699712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.334699297029278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1045731631425455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3365328322890342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0355909472608702, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4761879735323382, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1750555276348088, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.361953754371789, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6322333456919789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2447214793247992, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2496694273551438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2091269014603345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2851356220735043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12418205027301024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7289740428584175, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2581395888637583, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1298611445772767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4563485370339095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5080511866348103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0774890404358089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.281270591647659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.334699297029278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4711141192840076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2315671903906807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.571153150181877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2093634973952999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.186155284464327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.361953754371789, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6322333456919789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39342223306160823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2496694273551438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3878976716766531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2851356220735043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12418205027301024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7289740428584175, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2581395888637583, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1298611445772767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4563485370339095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5080511866348103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0774890404358089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1584478239839857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.334699297029278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4711141192840076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08503139563677808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0713868585922857, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008439503488236272, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4233022671581804, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6486400515364898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6322333456919789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39342223306160823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.42277425689506987, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3878976716766531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2851356220735043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0532783235827696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7289740428584175, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2581395888637583, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1298611445772767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7764538092145983, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5080511866348103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.049430366366977306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1584478239839857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.334699297029278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4449023597304205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2315671903906807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1767067794680233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2093634973952999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1750555276348088, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.361953754371789, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6322333456919789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39342223306160823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5012674789307694, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7729481343335352, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2851356220735043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12418205027301024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7289740428584175, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2581395888637583, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1298611445772767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4563485370339095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5080511866348103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0774890404358089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6682793701699712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.334699297029278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7550503612521284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7877286633618794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1767067794680233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.30920937709797436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1750555276348088, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.361953754371789, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6322333456919789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2447214793247992, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2496694273551438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2091269014603345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2851356220735043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12418205027301024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7289740428584175, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2581395888637583, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1298611445772767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4563485370339095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5080511866348103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0774890404358089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1584478239839857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.334699297029278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4711141192840076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9014365423704598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.394588374305419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15246755556580416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4233022671581804, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7642743597916941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2870702159494554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39342223306160823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5485133744559134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3878976716766531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2851356220735043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0532783235827696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5008144571648405, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5681592648989424, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1298611445772767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4563485370339095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7884030113081746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0774890404358089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1584478239839857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.334699297029278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4711141192840076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5735086960493492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1767067794680233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15246755556580416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.610446326958127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3174599680307364, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6322333456919789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3257985425313412, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2496694273551438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3878976716766531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2851356220735043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0532783235827696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6301317746951025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2581395888637583, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2673116821892708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4563485370339095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5080511866348103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0774890404358089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.879035152826807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.376769486692132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4711141192840076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2315671903906807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1767067794680233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15246755556580416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4233022671581804, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8606965241417048, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6322333456919789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39342223306160823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7998903069112935, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3878976716766531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2851356220735043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0532783235827696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4816133897788952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22589851284440682, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1298611445772767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4563485370339095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5080511866348103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0774890404358089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8571395144507186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.334699297029278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1045731631425455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3365328322890342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1767067794680233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15420562926694925, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.005755780193656551, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.361953754371789, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8118029498896455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2447214793247992, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2496694273551438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3108527797768008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2851356220735043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12418205027301024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1210286094723974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.42557270564866856, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1298611445772767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4563485370339095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5080511866348103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.165225720138503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1584478239839857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.334699297029278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1045731631425455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3365328322890342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0440402672944924, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2093634973952999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4233022671581804, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.361953754371789, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6322333456919789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39342223306160823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2496694273551438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2091269014603345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6453332301586965, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0532783235827696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7289740428584175, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7922650643807656, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08883397601186727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0891012982882105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5080511866348103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0774890404358089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6682793701699712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.231224472724515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4711141192840076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3365328322890342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1767067794680233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2093634973952999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4233022671581804, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.231074025024877, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6150185460568757, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.47187421600766355, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2496694273551438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2091269014603345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.16500581988489454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12418205027301024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7289740428584175, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6504141671878352, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1298611445772767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4563485370339095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29009216024568696, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0774890404358089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1584478239839857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.334699297029278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.435891079359099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2315671903906807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.479067465269716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15246755556580416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4233022671581804, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5701699563237934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6322333456919789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39342223306160823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2496694273551438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6934130611224996, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2851356220735043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0532783235827696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7289740428584175, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2581395888637583, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2972820556817609, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0208477309923098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6075313119193497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0774890404358089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0242721981440766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.334699297029278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0521765008196438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3365328322890342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1767067794680233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6879015985608172, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19523993606058504, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4257275944646928, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6322333456919789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7305465905194919, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2496694273551438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2091269014603345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5897974328974198, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12418205027301024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7289740428584175, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.34591843594138755, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1298611445772767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13332557081632812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5080511866348103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0774890404358089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6682793701699712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.334699297029278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7085088286212388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2315671903906807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1767067794680233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15246755556580416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4233022671581804, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.361953754371789, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6322333456919789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39342223306160823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2496694273551438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3878976716766531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1659528407310091, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9707231334913486, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7289740428584175, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09906034773092023, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2777873865115641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4563485370339095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5080511866348103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0774890404358089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1584478239839857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.334699297029278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4711141192840076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2315671903906807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1767067794680233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5323881811049644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.222500285610711, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7642743597916941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16264480344665194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39342223306160823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2496694273551438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3878976716766531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2851356220735043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25634072255837514, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9466557901540542, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2581395888637583, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1298611445772767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08563990862942289, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5080511866348103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0774890404358089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1584478239839857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.334699297029278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4711141192840076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2315671903906807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1767067794680233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15246755556580416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4233022671581804, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7642743597916941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6322333456919789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39342223306160823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2496694273551438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.622984359016863, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2851356220735043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0532783235827696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7289740428584175, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2581395888637583, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8984108964693897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8180817632198307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5080511866348103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0774890404358089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1584478239839857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.334699297029278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4711141192840076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2315671903906807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1767067794680233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15246755556580416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7789846689633796, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7642743597916941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6322333456919789, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37011422514209014, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2496694273551438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3878976716766531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2851356220735043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0532783235827696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7289740428584175, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2581395888637583, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7958648211822941, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.91476427041292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.124388957500063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8776118708794719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9208805231268418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03524983580069663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.640666684306262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.905712924762027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.883565170355631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49962288753271056, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.68871358092405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1629723119545363, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7408346501282326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14320416053702045, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8799303403339721, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5878080424144017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42096014757339517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6051999423618317, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.005715706551411959, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.772440360192152, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0754031013140017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.405839574915532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.124388957500063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8776118708794719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9208805231268418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03524983580069663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.640666684306262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.905712924762027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.127356272017868, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49962288753271056, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.68871358092405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1629723119545363, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.530625613494948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14320416053702045, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8799303403339721, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5878080424144017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42096014757339517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6051999423618317, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.005715706551411959, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.772440360192152, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7958648211822941, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.91476427041292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.124388957500063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8776118708794719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9208805231268418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03524983580069663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.640666684306262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.905712924762027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.883565170355631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5654811608069243, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6950080968837586, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.071507522227336, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7408346501282326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14320416053702045, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8799303403339721, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5878080424144017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.496101148780418, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6051999423618317, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.005715706551411959, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9177282774478615, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7958648211822941, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3089944378140759, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5399387737472344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8776118708794719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9208805231268418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08049981905599504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.640666684306262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.905712924762027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.594830695215063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49962288753271056, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.68871358092405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1629723119545363, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7408346501282326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14320416053702045, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5028549168891382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5878080424144017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42096014757339517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6051999423618317, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.005715706551411959, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9177282774478615, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3946689486672148, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.91476427041292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.124388957500063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.402855798922802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4093207321129477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03524983580069663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4551026023976656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.044103050999547, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.883565170355631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49962288753271056, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.68871358092405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.649028972323957, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7408346501282326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14320416053702045, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8799303403339721, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5878080424144017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42096014757339517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6051999423618317, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.005715706551411959, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23532156580996377, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7958648211822941, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.91476427041292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.124388957500063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8776118708794719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9208805231268418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03524983580069663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.640666684306262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8119318384799663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.061022567895053115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49962288753271056, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.68871358092405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1629723119545363, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9074670119278851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14320416053702045, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0016972766960968, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5878080424144017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42096014757339517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6051999423618317, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2901557740996276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5774036961499371, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.72952322348743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.233553858729976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.124388957500063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6183771956510458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9208805231268418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03524983580069663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.640666684306262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.905712924762027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.883565170355631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5610142855653291, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1817822266295723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.821637131958271, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3835911924940767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.01582237968574879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8799303403339721, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5878080424144017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23020544225528183, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7452139547404197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.005715706551411959, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.28024398464734934, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7958648211822941, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6769935384027068, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.124388957500063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8065396370952032, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9208805231268418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03524983580069663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8069933931348177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8119318384799663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.932065203332434, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02500055147781577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.68871358092405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1629723119545363, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7408346501282326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14320416053702045, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5007624361637284, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5878080424144017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42096014757339517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6051999423618317, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.005715706551411959, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3999189992401675, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8372388600000715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3819618737341377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.124388957500063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8776118708794719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9208805231268418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05874855152142211, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.640666684306262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.905712924762027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6637430545731362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25837745261494754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5844259622319399, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1629723119545363, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0711397144651076, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14320416053702045, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5861538738515718, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1688620241763203, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2246399661285419, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38110862641202115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.005715706551411959, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3299240565029071, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7958648211822941, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.91476427041292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41363694619255853, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8776118708794719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9208805231268418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26349006866373736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.640666684306262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1071022374019694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.3450274772275566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49962288753271056, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.68871358092405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1629723119545363, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7408346501282326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14320416053702045, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8799303403339721, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8190715652363807, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3271924509754779, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6549930674592193, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.005715706551411959, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9177282774478615, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7958648211822941, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.261433039357311, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.124388957500063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8776118708794719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9208805231268418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.43253834583884365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8139136592667651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8119318384799663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.883565170355631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6735275448366387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.68871358092405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.649028972323957, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7408346501282326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.01582237968574879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8799303403339721, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5878080424144017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42096014757339517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6051999423618317, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06310975782416764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.772440360192152, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0631089580046744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8670588216871984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.124388957500063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.333370299524188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9208805231268418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3088754201054515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8795098995996278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.905712924762027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.480543223628443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.192389808126059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7317089821232938, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1629723119545363, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7408346501282326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.09121819915534182, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8799303403339721, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7616809061019778, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27520452340367474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7676077061206334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.205976529681962, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.772440360192152, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6685857007874039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.91476427041292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.124388957500063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5888851739374241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.172763688485746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03524983580069663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.640666684306262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8654888916627352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.883565170355631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49962288753271056, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.68871358092405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6799200115896644, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7408346501282326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14320416053702045, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8799303403339721, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5878080424144017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42096014757339517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6051999423618317, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35644473447916947, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9177282774478615, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9214989194731082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3727090757544451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.727369678710921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.686521332739275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1483388409186712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1946716965139452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7750783647641892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7522967548077197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3962887417978599, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.053422561032943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7464969311853131, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6745343571932338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0942125395099462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.443998202751962, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3267454057999997, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8842383796129086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.48282169199106195, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.25379613494303876, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17308722565585105, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9214989194731082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.317073044566645, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3826086630043121, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.686521332739275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1483388409186712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9528263783997148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1946716965139452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7750783647641892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7522967548077197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6246143017121822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.6621406681739925, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.246391572492353, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6745343571932338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0942125395099462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2434025295549191, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.732599498857067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8842383796129086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3225838845200377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33777772215464447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23234009937286337, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9214989194731082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3727090757544451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.727369678710921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.686521332739275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1483388409186712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2567971003145408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1946716965139452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7750783647641892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7522967548077197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3962887417978599, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.56116034011815, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7464969311853131, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6745343571932338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48966921156215093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.443998202751962, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3267454057999997, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6632790677516816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5975625458021883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6242231650657755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17308722565585105, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6528695215082234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4320495545897869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.727369678710921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.686521332739275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.049662306870584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7448022120147243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1946716965139452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08329197460540727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7522967548077197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3962887417978599, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.053422561032943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7464969311853131, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.18195696850771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0942125395099462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4157426200153057, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3267454057999997, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8842383796129086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3225838845200377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.25379613494303876, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29018000928466026, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9214989194731082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4320495545897869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.727369678710921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6138144383724307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1483388409186712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9751735094158462, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6978032474148947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24701416457966374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7522967548077197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3962887417978599, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6588461311021954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7464969311853131, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6745343571932338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0942125395099462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2434025295549191, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.028067529535619, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8842383796129086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3225838845200377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24176134556488038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2037125206948291, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9214989194731082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3727090757544451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.875396883100592, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.686521332739275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0827864962652105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5075983526558607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1946716965139452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7750783647641892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7522967548077197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3962887417978599, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.053422561032943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44294732584681906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.834784065529512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0942125395099462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2434025295549191, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3267454057999997, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2348714459464447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3225838845200377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23519989954924606, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23234009937286337, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09565442891409659, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4320495545897869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.727369678710921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.686521332739275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1483388409186712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9232437670295128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1946716965139452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7750783647641892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8783107611408014, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3962887417978599, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.053422561032943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7464969311853131, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6745343571932338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0942125395099462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8362138720524134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3267454057999997, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8842383796129086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3225838845200377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0620543113200742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6428620290187526, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4586389977168364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8996329118717676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8583569266021347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2761700371020541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6682793701699712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.349333405348367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9419407946670446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4857078485147347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8641791071905258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6838029067559172, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.73633893624227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.17790274467418898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.509764387775067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9670507755338518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4376886947488417, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2497187115481063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5147931881919954, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0017959793825842174, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.118673756392138, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32869025437911276, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8807470436290068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17865977091504703, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8583569266021347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5237473583458603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35689953847112665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.349333405348367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9419407946670446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4857078485147347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33854088453512193, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5597399969369415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.73633893624227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.17790274467418898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.509764387775067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8796782376586255, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.489242837836651, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2497187115481063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9915702013027838, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0017959793825842174, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8819960402437008, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32869025437911276, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8807470436290068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6423251225390797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8583569266021347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4355200702504245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35689953847112665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.349333405348367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9419407946670446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4857078485147347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19152849515214415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7413805601102846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2338610958075547, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.17790274467418898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.509764387775067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8796782376586255, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24377910310444587, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2497187115481063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9915702013027838, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46934128151936905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8819960402437008, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32869025437911276, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8807470436290068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4547279034574373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8583569266021347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8715898787073899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35689953847112665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.349333405348367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9419407946670446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09758973802512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19805445998942656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7413805601102846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.73633893624227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.003096443585699, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8606358844926254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8796782376586255, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.489242837836651, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2497187115481063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9915702013027838, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0017959793825842174, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8819960402437008, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32869025437911276, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8807470436290068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10067388027157986, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8359865166750504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12202799560647637, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35689953847112665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.349333405348367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7516955474372302, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08112842300042877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33854088453512193, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5271261559499165, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5963461291709382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1404609459111532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.509764387775067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8796782376586255, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.489242837836651, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2497187115481063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9915702013027838, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.896267823472408, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8819960402437008, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32869025437911276, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8807470436290068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10067388027157986, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.949363873747574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8715898787073899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35689953847112665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4017951755022027, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9419407946670446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4857078485147347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19087795590917572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7413805601102846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.023443155168413332, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34355381381004246, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.509764387775067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8796782376586255, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.489242837836651, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2497187115481063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8514155790920909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.32056495933006735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8819960402437008, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32869025437911276, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4586389977168364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2584304688755446, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8583569266021347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2761700371020541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6682793701699712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.349333405348367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.529786625117796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4857078485147347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5371120512313985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6838029067559172, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.73633893624227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.680897573363362, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.509764387775067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9952813959257439, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4376886947488417, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2497187115481063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.181501970365842, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5935970508474905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.118673756392138, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32869025437911276, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30632916140092914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8996329118717676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8583569266021347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2761700371020541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.712738874498342, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.349333405348367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9419407946670446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4857078485147347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4992146436431512, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6838029067559172, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.73633893624227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.17790274467418898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.509764387775067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9670507755338518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4376886947488417, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.419072294714186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5147931881919954, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0017959793825842174, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.118673756392138, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32869025437911276, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0406440463635835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06997126883847579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.530569486405705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7933159721429663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35689953847112665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.349333405348367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0820029892317233, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4857078485147347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8077027785722386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7413805601102846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.73633893624227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.220075558471575, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3250930957895284, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8796782376586255, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.489242837836651, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2497187115481063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.502967988415374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10411628240749757, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1958081027002034, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3509438176582824, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22796693428036152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10067388027157986, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.819138645044177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8715898787073899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.234650819198979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.054151204912422535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9419407946670446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4857078485147347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33854088453512193, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7413805601102846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0703538922001472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.17790274467418898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.509764387775067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.631324994366543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.489242837836651, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6298377082449313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9915702013027838, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0017959793825842174, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.868772902105728, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32869025437911276, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5606083994303304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.506360842384106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18651859361838707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2914735887369482, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16372598330403754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9391178613241189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3535544952341494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.163418202589123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2558320735365198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0794588919148658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0781127355747344, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9990125548726435, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.048480581103343, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7496516687697113, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.795837189553707, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1604989079934063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6198091719202348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.425064263649264, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.224300172565922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7081358237657573, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17214894166510974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.506360842384106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18651859361838707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2914735887369482, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06264222701252137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9391178613241189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3535544952341494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.163418202589123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2558320735365198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0794588919148658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9053467683865541, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9787526005411039, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.048480581103343, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7496516687697113, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.795837189553707, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1604989079934063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6198091719202348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.425064263649264, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9092689661420406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7081358237657573, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5606083994303304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.331405858289318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18651859361838707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2914735887369482, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09842785302190582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2213159858058331, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8411322595360051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6157971833480382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.165543761179325, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7443974595575913, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8847333421971559, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9990125548726435, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.3528718592210875, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7496516687697113, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4910225368659384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1604989079934063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7594870748407918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.425064263649264, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.0269018910450027, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7081358237657573, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5606083994303304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.331405858289318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18651859361838707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6598946013193363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16372598330403754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2213159858058331, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8411322595360051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.163418202589123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8287142108515698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.342510662790804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0781127355747344, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9990125548726435, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.048480581103343, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7496516687697113, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.795837189553707, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1604989079934063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6198091719202348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3955129656737846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.0269018910450027, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7081358237657573, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.525935445955378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.8044911461091915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8055812315793627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34624365613007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4287560737169818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6967010210785389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3801058007729823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9165801711009174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.832388769616613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0904942174934704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28447451908079074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46519024310677726, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9692762704200228, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9693345594302969, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5464823140341515, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.7153449250097013, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32087414183755925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2801275554599128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6236612896567864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29953625796987055, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.525935445955378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.8044911461091915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8055812315793627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34624365613007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2386089313085975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1137281275208777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8033582796626948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2106990404212328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11093327257566499, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.727423705740445, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.040629505774991165, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46519024310677726, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9692762704200228, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5876347041754524, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5464823140341515, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.078531715268019, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32087414183755925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2801275554599128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2265990226359329, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29953625796987055, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.525935445955378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.8044911461091915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8508452605953655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34624365613007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4287560737169818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6967010210785389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3801058007729823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9165801711009174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.832388769616613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0904942174934704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28447451908079074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46519024310677726, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9692762704200228, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9693345594302969, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6959384263313678, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.7153449250097013, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0570656834571424, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6100371529015025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.735567043789705, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22124011556011905, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.525935445955378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.8044911461091915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7271784995651145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34624365613007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4287560737169818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3371082044079676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3801058007729823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.116400984062231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8257566949754548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6409882380377632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28447451908079074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46519024310677726, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9692762704200228, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5514870051113276, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.035655704525442644, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.7153449250097013, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32087414183755925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2801275554599128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6236612896567864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29953625796987055, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.8044911461091915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0773676479296403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34624365613007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6084057977418417, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6967010210785389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3801058007729823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9165801711009174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4482745445761953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1306297687836426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1510331107795969, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46519024310677726, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9692762704200228, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9693345594302969, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5464823140341515, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.626832072187339, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2801275554599128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6236612896567864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2091517773780953, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.525935445955378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.8044911461091915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0773676479296403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34624365613007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2386089313085975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9632875595262984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49897942139317825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4504320026324737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3273179497966918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1306297687836426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8292220145400233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7450527380853362, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2472450019596406, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9693345594302969, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5464823140341515, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.3130470854297434, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.626832072187339, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18653008775871127, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03747611595541944, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9971779126750309, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6730953842415595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.8044911461091915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4059623891529265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34624365613007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2386089313085975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6229553007799162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3801058007729823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8027878236186177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4482745445761953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1306297687836426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1510331107795969, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46519024310677726, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9692762704200228, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9697121253908558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5464823140341515, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.7153449250097013, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.626832072187339, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2801275554599128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6236612896567864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8565497547043577, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.525935445955378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.270466283340797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8055812315793627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34624365613007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1975485735739049, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6967010210785389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3801058007729823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.35899302551198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.832388769616613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.20638082244402, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32810198856296335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46519024310677726, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9692762704200228, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9693345594302969, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5464823140341515, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.027841511389391, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11403280596910362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2801275554599128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6236612896567864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29953625796987055, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.487212692028522, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.702272416414916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8747018287456068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34624365613007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4287560737169818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6967010210785389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3801058007729823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9165801711009174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.832388769616613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9704865667602489, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28447451908079074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46519024310677726, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9692762704200228, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9693345594302969, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5464823140341515, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.7153449250097013, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2920612425423148, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2833943560469507, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6236612896567864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29953625796987055, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9728409627426688, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4795137575676978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8055812315793627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34624365613007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4287560737169818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19200490982047358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3801058007729823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9165801711009174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.832388769616613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0904942174934704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28447451908079074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1808489664020556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9692762704200228, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9393244544449879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.00622730549930961, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.7153449250097013, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32087414183755925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2801275554599128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6236612896567864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29953625796987055, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.007780764008217617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.466822129000993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.113982478961817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3745879364686761, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6382270540131314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8133268291633132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1077065351206365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0841471949088342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7497582190986956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7183761346872939, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9388416631679635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3423047872884686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3724334192720682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9238705053860937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4474265118348058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8425988125468495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0913470289361995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3554707133053343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16199572876368626, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8852868701092382, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.007780764008217617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.466822129000993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.113982478961817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4563715311701783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6382270540131314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8546140621872447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9714675702042999, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0841471949088342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.833704278924157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7183761346872939, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9388416631679635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5312371124588373, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3724334192720682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9238705053860937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4474265118348058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8425988125468495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0913470289361995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3554707133053343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12473862539204925, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.790397482526173, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.007780764008217617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.466822129000993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.113982478961817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3745879364686761, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6382270540131314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8546140621872447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1077065351206365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8483229043875904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.7324076614143165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2050169488330509, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6711754997701336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3423047872884686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3724334192720682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.19955904384570478, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4474265118348058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.449325912963237, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3281433256842554, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3554707133053343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16199572876368626, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.706970776804071, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6779134049648583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.466822129000993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2495138398401502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3745879364686761, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6382270540131314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8133268291633132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1077065351206365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0841471949088342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7497582190986956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7696769321583339, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9388416631679635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.747917203273155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3724334192720682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7515761343593825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4474265118348058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.449325912963237, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0913470289361995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8957115157212696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16199572876368626, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1089846441665525, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.007780764008217617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.466822129000993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.113982478961817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3745879364686761, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.213969342980547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8546140621872447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2250651356540154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0841471949088342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.51270825696769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7183761346872939, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9388416631679635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3423047872884686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3724334192720682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.42207391009400996, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4474265118348058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.449325912963237, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0913470289361995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.987288989053577, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16199572876368626, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5842767538776488, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.007780764008217617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.466822129000993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.113982478961817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3745879364686761, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6382270540131314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8133268291633132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1077065351206365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0438429098886561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7497582190986956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7183761346872939, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9388416631679635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3423047872884686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3724334192720682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9238705053860937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4474265118348058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8425988125468495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0913470289361995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6501820717898104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16199572876368626, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8852868701092382, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.007780764008217617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.466822129000993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.113982478961817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3745879364686761, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6382270540131314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3214622834953255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1077065351206365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0841471949088342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.51270825696769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7183761346872939, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9388416631679635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3999882955167537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.344659562545353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9238705053860937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9212931413871784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3191559660610912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.27629136913631, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3554707133053343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16199572876368626, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8364921345371079, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.007780764008217617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.466822129000993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3138561545865464, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3745879364686761, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6382270540131314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8133268291633132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1077065351206365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0841471949088342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.51270825696769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7183761346872939, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9388416631679635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.921450395867375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3724334192720682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9238705053860937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4474265118348058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.449325912963237, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.730031548236442, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8854034020442694, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16199572876368626, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5842767538776488, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.02228490745857752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.466822129000993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.113982478961817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8197359423984096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6382270540131314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8546140621872447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1077065351206365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0841471949088342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7497582190986956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.67289972758832, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9388416631679635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3423047872884686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3724334192720682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9238705053860937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4474265118348058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8425988125468495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09381734403063313, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4572954621243766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21909487422524457, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.9623617095526735, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.007780764008217617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.466822129000993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.113982478961817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3745879364686761, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2589477052069817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8133268291633132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1077065351206365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24451903135470998, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7497582190986956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7183761346872939, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9388416631679635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5198718427778775, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3724334192720682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9238705053860937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4474265118348058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8425988125468495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16095668205138525, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3554707133053343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3432205706517116, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8852868701092382, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39353914063051776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.466822129000993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.113982478961817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5437947357491002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.367681190700357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8133268291633132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2073135543904532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0841471949088342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7497582190986956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.132131124800666, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9388416631679635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3423047872884686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3724334192720682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9238705053860937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4474265118348058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.449325912963237, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0913470289361995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.401209677686137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3428813419485623, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5842767538776488, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6925530169305238, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3592873447562494, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.431204468677615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0509132208963749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0972279156338733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2735897446831275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3666725369228745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10205791093811678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.257766152795242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2093634973952999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13032127286669581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6029714755587263, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4669342687195044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7668960315584917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8853287347521417, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.504258284373519, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.017028940019572086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.172240366066702, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4807366959308631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3042759839332632, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40963556069114815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3592873447562494, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.431204468677615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08973274127474745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.845278062114129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2735897446831275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3666725369228745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10205791093811678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.3688930176955534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2093634973952999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13032127286669581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6029714755587263, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08967478068352175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6512296782470796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8853287347521417, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6958085735286037, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.017028940019572086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2792558900408584, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4807366959308631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3042759839332632, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40963556069114815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3592873447562494, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.431204468677615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0509132208963749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0972279156338733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2735897446831275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3666725369228745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8815627715974668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.865949876959258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2093634973952999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13032127286669581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6029714755587263, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6717019768235006, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7668960315584917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8853287347521417, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6958085735286037, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1256274929205268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33603932816170645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4807366959308631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3042759839332632, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40963556069114815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3592873447562494, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8823038151135236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0509132208963749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6089350470060224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2735897446831275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3666725369228745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12231294163154055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.865949876959258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2093634973952999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13032127286669581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6029714755587263, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7975581134391778, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7668960315584917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8853287347521417, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6958085735286037, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.017028940019572086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.29681918806443264, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.31329008849560835, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7652350696195771, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40963556069114815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5483653529478371, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.431204468677615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02683649943093158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0972279156338733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2735897446831275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6978437241995883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2326447330572704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.865949876959258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2259365817140387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2899509129017621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6029714755587263, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5659050681500404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7668960315584917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8853287347521417, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6958085735286037, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6472821057310527, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2792558900408584, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8372674891036525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3042759839332632, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40963556069114815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4713748757204252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.431204468677615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0509132208963749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0972279156338733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2735897446831275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3666725369228745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10205791093811678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.865949876959258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2093634973952999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13032127286669581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6029714755587263, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4669342687195044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7668960315584917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8853287347521417, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.177829154361168, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.017028940019572086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4266104714107959, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4807366959308631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3042759839332632, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40963556069114815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3592873447562494, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.431204468677615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0509132208963749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.826349131641825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2735897446831275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3666725369228745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20606060828635464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.865949876959258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2093634973952999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13032127286669581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6029714755587263, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4669342687195044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7668960315584917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8853287347521417, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0508638474019705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.017028940019572086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2792558900408584, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4807366959308631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14741029558663654, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40963556069114815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.045850720320063876, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.431204468677615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1310993564355161, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.768054831798688, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2735897446831275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3666725369228745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10205791093811678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16501625249832674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22200536689932998, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13032127286669581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6029714755587263, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4669342687195044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7668960315584917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22488493728978498, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6958085735286037, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.017028940019572086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2792558900408584, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6512754965616749, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3042759839332632, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2081080648358786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3592873447562494, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.807177681214797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0509132208963749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0972279156338733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2546734245001485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3666725369228745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10205791093811678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.865949876959258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2093634973952999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13032127286669581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6029714755587263, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4669342687195044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7668960315584917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8853287347521417, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6958085735286037, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.017028940019572086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2792558900408584, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4807366959308631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3042759839332632, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.05018252303682147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3592873447562494, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.431204468677615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0509132208963749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.319029077248871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2735897446831275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22133744453416093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10205791093811678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.301207129501031, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2093634973952999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3455754975080879, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6106253067887546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4669342687195044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7668960315584917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8853287347521417, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6958085735286037, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.017028940019572086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2792558900408584, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4807366959308631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3042759839332632, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4508821945331765, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3180228102319169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.431204468677615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0509132208963749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0972279156338733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2735897446831275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3666725369228745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10205791093811678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.865949876959258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2093634973952999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13032127286669581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.131721813154388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4220245282508312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7668960315584917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5761567106697747, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6958085735286037, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.043423797298751225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2792558900408584, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4807366959308631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12151234215139706, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40963556069114815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6488102050593999, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.431204468677615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0509132208963749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0972279156338733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2735897446831275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3666725369228745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10205791093811678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.865949876959258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2093634973952999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.20126781578450026, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6029714755587263, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9889607093764043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7668960315584917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8853287347521417, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6958085735286037, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.017028940019572086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2792558900408584, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4807366959308631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10774153284836124, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7867972700529383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6539592062536697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6870622818819434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5109521228546812, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6382270540131314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5483527177759389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4565647603705685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4685286225395433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8190233294677058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6114243544448041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27620779065456325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.731695960520859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12235587333489803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8811371900441066, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4729961535990804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8482335371593483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9581330035798227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4851814678512874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5036120195480007, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.097553551518028, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0974928277035005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8397194010454605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5166485442661809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1747273267348946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6382270540131314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5483527177759389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7884926800095357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.038719169066819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8190233294677058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2950025737087802, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7553014297684433, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7524599742033145, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.04512797538736221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8811371900441066, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8063027557259512, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.901437583046008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9581330035798227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6462799236617125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3795735585488593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.004005244613547492, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7867972700529383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2715708656475155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.646556591188509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30749820858339083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6382270540131314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8765219537711089, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.026394137880696722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4685286225395433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.736990152204579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6114243544448041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7553014297684433, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1062943056349424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2790838158526069, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8811371900441066, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4729961535990804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.421260834466301, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8380249772347426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8155724600068055, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3799914409329506, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7610541204683443, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.213224959733083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2715708656475155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.646556591188509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48175403118248017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6382270540131314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5483527177759389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6883343062608573, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0750187239270943, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8190233294677058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6114243544448041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4143321580533341, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4034193275860243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0099411335793569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8811371900441066, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4729961535990804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11438775943606538, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3589061373119677, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3689819924689783, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8020300600224081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.147131058614824, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8172561373465351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2715708656475155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9098817741689422, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7208394791425485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.806023109361936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8801245540673976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4565647603705685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4066474556775974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8190233294677058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6114243544448041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4143321580533341, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.373919671383332, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12235587333489803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.420028989857324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4729961535990804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8482335371593483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9581330035798227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6051723867154797, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.658114828992613, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7395246597192024, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6007822650460573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6488945573890863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5166485442661809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1747273267348946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6382270540131314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10292575797969761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5398992345721165, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.038719169066819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6463743019887993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2950025737087802, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7553014297684433, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7524599742033145, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.04512797538736221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8811371900441066, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0038730092899906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3125740617816375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2235406530449728, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1061114089007176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18203956114263897, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.020324907551755977, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.213224959733083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.844570678185193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5949758937322585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48175403118248017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7478273332562473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.284896102677714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4565647603705685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4685286225395433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8190233294677058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6114243544448041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3490251081488052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7524599742033145, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2790838158526069, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7772764664823887, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4729961535990804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6504578739567868, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9581330035798227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.779519088211371, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2615572725060344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.097553551518028, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8757668734722595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6539592062536697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6870622818819434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48175403118248017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6382270540131314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5483527177759389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4565647603705685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4685286225395433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8190233294677058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4054490125354877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0931810369051678, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.731695960520859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12235587333489803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8811371900441066, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4729961535990804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19625189786121144, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9581330035798227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8126569897838058, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7469491394655777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2659500007433233, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6007822650460573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6539592062536697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1529123315668337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5109521228546812, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.701422116561358, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5483527177759389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4565647603705685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.017775285522269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6463743019887993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9087110257120663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7553014297684433, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7524599742033145, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.920496174546328, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4224449847030458, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4729961535990804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3125740617816375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3893933950873123, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4851814678512874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9860258603776488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.097553551518028, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9359894379663054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2715708656475155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.646556591188509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48175403118248017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2092123511797386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5483527177759389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4565647603705685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4685286225395433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2313063579108141, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6114243544448041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4924626769109193, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.41466135282105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2790838158526069, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8811371900441066, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4686164378345216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1729235799080524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9581330035798227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8126569897838058, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3114558001195606, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6601152511108523, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45532105651337007, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6924835634439646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10335165848475136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7208394791425485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.149213015495861, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5483527177759389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4565647603705685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4685286225395433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8190233294677058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6633871891618235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.387419783113929, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8409042450479474, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2790838158526069, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03307127508037999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4729961535990804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8482335371593483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9581330035798227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4851814678512874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5036120195480007, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.147131058614824, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7867972700529383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2715708656475155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6870622818819434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5109521228546812, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0179505998510185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9614402321847446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4565647603705685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04041453791212013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8190233294677058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6114243544448041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8340791054775673, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.731695960520859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12235587333489803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9409653658377588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06702408384412539, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8482335371593483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9581330035798227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.2201804191713994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5036120195480007, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.097553551518028, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7867972700529383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6445911474341215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2442215613790591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5109521228546812, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7284586433673479, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5483527177759389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4565647603705685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4685286225395433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8190233294677058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.137897138563205, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27620779065456325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.731695960520859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12235587333489803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8811371900441066, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4729961535990804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8482335371593483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9581330035798227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4851814678512874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5036120195480007, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.097553551518028, enabled: true}
species:
  - id: 97
    best_fitness: 9.972680712014105
    last_improved: 96
    created: 64
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019]
    representative:
      id: 9906
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.1298611445772767, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4563485370339095, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.5080511866348103, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.0774890404358089, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.1584478239839857, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.334699297029278, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.4711141192840076, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2315671903906807, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.1767067794680233, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.15246755556580416, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4233022671581804, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.7642743597916941, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6322333456919789, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.39342223306160823, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2496694273551438, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.3878976716766531, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.2851356220735043, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0532783235827696, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7289740428584175, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.2581395888637583, enabled: true}
  - id: 99
    best_fitness: 10
    last_improved: 68
    created: 68
    members: [10020, 10021, 10022, 10023, 10024, 10029]
    representative:
      id: 9910
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8755009528893258, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5988930601815703, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.7992632056166342, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.5675836309360585, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8267613062955568, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.44236049929209453, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.7651116711041106, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.18553075966755395, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.023497187893132, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.49962288753271056, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.4724578346153128, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.937442700574883, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.9757071962333805, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.2998262209640735, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.495114352261425, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5878080424144017, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.42096014757339517, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3994946464911764, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7696337074603165, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5340146159662835, enabled: true}
  - id: 114
    best_fitness: 10
    last_improved: 87
    created: 76
    members: [10033, 10034, 10035, 10036, 10037, 10038, 10039]
    representative:
      id: 9919
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9214989194731082, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.3727090757544451, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.727369678710921, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.686521332739275, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.1483388409186712, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9757796380113555, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1946716965139452, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7750783647641892, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.7522967548077197, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3962887417978599, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.053422561032943, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.7464969311853131, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.6745343571932338, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0942125395099462, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.443998202751962, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.3267454057999997, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8842383796129086, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.48282169199106195, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.25379613494303876, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.17308722565585105, enabled: true}
  - id: 123
    best_fitness: 8.375803246125079
    last_improved: 90
    created: 82
    members: [10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049]
    representative:
      id: 9930
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8807470436290068, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.10067388027157986, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.8583569266021347, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8715898787073899, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.35689953847112665, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.349333405348367, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.9419407946670446, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.4857078485147347, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.33854088453512193, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7413805601102846, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.73633893624227, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.17790274467418898, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.509764387775067, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8796782376586255, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.489242837836651, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.2497187115481063, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9915702013027838, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.0017959793825842174, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.8819960402437008, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.32869025437911276, enabled: true}
  - id: 126
    best_fitness: 10
    last_improved: 95
    created: 87
    members: [10050, 10051, 10052, 10053]
    representative:
      id: 9998
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7983066311643052, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.506360842384106, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.18651859361838707, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.4242898406132232, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.16372598330403754, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2213159858058331, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8755768846208691, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.163418202589123, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2558320735365198, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0794588919148658, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.0781127355747344, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9990125548726435, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 5.3528718592210875, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7496516687697113, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.4910225368659384, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.1604989079934063, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6198091719202348, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.425064263649264, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 4.179983710668383, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.26020247353866766, enabled: true}
  - id: 129
    best_fitness: 8.32894891315426
    last_improved: 92
    created: 88
    members: [10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063]
    representative:
      id: 9950
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.525935445955378, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.865183811512836, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.8055812315793627, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.0202180129693893, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.4287560737169818, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6967010210785389, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9345645130888451, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.9165801711009174, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2866722216096345, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0904942174934704, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.28447451908079074, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.46519024310677726, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.41726796137573086, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.24854212427346356, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5464823140341515, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.991265176012732, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.32087414183755925, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2801275554599128, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6236612896567864, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.1955544286019042, enabled: true}
  - id: 132
    best_fitness: 8.806048530315735
    last_improved: 95
    created: 90
    members: [10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074]
    representative:
      id: 9956
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.129082496729016, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.466822129000993, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.113982478961817, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3745879364686761, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.6024291034335274, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8133268291633132, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.1077065351206365, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1013595269491672, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.7497582190986956, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.7183761346872939, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9388416631679635, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.3423833387577857, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8230833322919249, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9238705053860937, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.4474265118348058, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.12274157052002732, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.0913470289361995, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.2541765642008156, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.16199572876368626, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.8852868701092382, enabled: true}
  - id: 135
    best_fitness: 6.378048138458332
    last_improved: 97
    created: 96
    members: [10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086]
    representative:
      id: 9967
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.40963556069114815, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3592873447562494, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.9269247527129982, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.0509132208963749, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.0972279156338733, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2735897446831275, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.15999365141148858, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.10205791093811678, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.865949876959258, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2093634973952999, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.13032127286669581, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.6029714755587263, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4669342687195044, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.12001426157674233, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8853287347521417, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.6958085735286037, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.017028940019572086, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5101706857502574, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4807366959308631, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.3042759839332632, enabled: true}
  - id: 137
    best_fitness: 9.78478425887645
    last_improved: 98
    created: 97
    members: [10087, 10088, 10089, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9977
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.1322903820301422, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.2715708656475155, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9098817741689422, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.48175403118248017, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.6382270540131314, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5483527177759389, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4565647603705685, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.4685286225395433, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8190233294677058, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.08833700620271, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.7553014297684433, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.7524599742033145, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7926459004496531, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.3901331488979405, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.22292019732444102, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8482335371593483, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9581330035798227, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.4851814678512874, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.5036120195480007, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.9041440868712884, enabled: true}
  - id: 140
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10025, 10026, 10027, 10028, 10030, 10031, 10032]
    representative:
      id: 10025
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7958648211822941, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.91476427041292, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.124388957500063, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8776118708794719, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.9208805231268418, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.03524983580069663, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.640666684306262, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.8119318384799663, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.061022567895053115, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.49962288753271056, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.68871358092405, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.1629723119545363, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.9074670119278851, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.14320416053702045, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.0016972766960968, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5878080424144017, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.42096014757339517, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.6051999423618317, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.2901557740996276, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5774036961499371, enabled: true}
  - id: 141
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10090]
    representative:
      id: 10090
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.213224959733083, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.2715708656475155, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.646556591188509, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.48175403118248017, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.6382270540131314, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5483527177759389, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6883343062608573, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.0750187239270943, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8190233294677058, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.6114243544448041, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4143321580533341, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.4034193275860243, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.0099411335793569, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8811371900441066, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.4729961535990804, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.11438775943606538, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.3589061373119677, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.3689819924689783, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8020300600224081, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.147131058614824, enabled: true}
champion:
  fitness: 10
  generation: 6
  genome:
    id: 687
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7561197441491967, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4745813465382185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1610198679710775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5921089036479263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8703473668039459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05408681697610396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7760648130468348, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6813091098324305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4058398943425532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8321487109604562, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7960294543011688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4035145556814731, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33244707676755764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6472602882132295, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2694723587646966, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25205556519539507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9335391510410506, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48390749506348185, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8758101553310798, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2272686443399996, enabled: true}
history:
  - [0, 0.00023206676177469696, 2.693151644219791e-06, 2.3306592733134303e-05, 0, 71, 3, 6, 20, 0]
  - [1, 4.024962182851503, 0.04700670999557454, 0.40257628897762554, 0, 120, 3, 6, 20, 0]
  - [2, 4.024962182851503, 0.16387315587020018, 0.5773220273169068, 0, 200, 9, 6, 20, 0]
  - [3, 8.140082389108729, 0.38910448011781157, 1.3275449866315006, 0, 345, 5, 6, 20, 0]
  - [4, 8.227689158125921, 1.0475061623244823, 2.0545950291898274, 0, 488, 5, 6, 20, 0]
  - [5, 8.227689158125921, 1.0909735832296386, 2.056564674933792, 0, 500, 4, 6, 20, 0]
  - [6, 10, 1.1134220125693608, 2.0474170620549392, 0, 687, 7, 6, 20, 0]
  - [7, 10, 1.110974700511516, 2.293304026099251, 0, 776, 7, 6, 20, 0]
  - [8, 10, 1.2819916706346408, 2.3205728517660886, 0, 816, 8, 6, 20, 0]
  - [9, 10, 1.2222448892681368, 2.2438139887093107, 0, 904, 9, 6, 20, 0]
  - [10, 10, 1.9795983158834125, 3.2236762101144434, 0, 1007, 9, 6, 20, 0]
  - [11, 10, 2.228657245564116, 3.265497939605454, 0, 1100, 8, 6, 20, 0]
  - [12, 10, 1.9215920938317865, 3.1806126787406366, 0, 1200, 7, 6, 20, 0]
  - [13, 10, 2.0864187879629226, 3.197521513417856, 0, 1300, 7, 6, 20, 0]
  - [14, 10, 1.8019544667794427, 2.8276730346498953, 0, 1400, 8, 6, 20, 0]
  - [15, 10, 1.7721198754023615, 3.0153225403342288, 0, 1504, 8, 6, 20, 0]
  - [16, 10, 1.905469310286225, 3.012242358260268, 0, 1611, 8, 6, 20, 0]
  - [17, 10, 1.8606868456099435, 2.5998508824752284, 0, 1700, 7, 6, 20, 0]
  - [18, 10, 1.4767811351946785, 2.786373672787135, 0, 1800, 6, 6, 20, 0]
  - [19, 10, 1.6028339905452618, 2.7924752940259525, 0, 1900, 7, 6, 20, 0]
  - [20, 10, 1.5179249394035685, 2.863377195349893, 0, 2000, 8, 6, 20, 0]
  - [21, 10, 1.8352083343156074, 2.978570919126603, 0, 2100, 8, 6, 20, 0]
  - [22, 10, 2.2836118073775116, 3.000916702414508, 0, 2200, 6, 6, 20, 0]
  - [23, 10, 1.716347187583678, 2.9040515412550354, 0, 2300, 11, 6, 20, 0]
  - [24, 10, 1.8182320082563566, 2.778575091930674, 0, 2400, 6, 6, 20, 0]
  - [25, 10, 1.690781707303521, 2.79978362815755, 0, 2500, 9, 6, 20, 0]
  - [26, 10, 2.0519198420117437, 2.750894715999119, 0, 2600, 6, 6, 20, 0]
  - [27, 10, 1.5835346117366051, 2.5915689749416213, 0, 2700, 6, 6, 20, 0]
  - [28, 10, 1.8940590006024147, 2.8845571481083585, 0, 2800, 6, 6, 20, 0]
  - [29, 10, 1.8882712914775117, 2.9406903297022673, 0, 2900, 7, 6, 20, 0]
  - [30, 10, 1.7649092936626596, 2.6348125405114606, 0, 3000, 7, 6, 20, 0]
  - [31, 10, 1.8763603551604167, 2.754934761129488, 0, 3100, 10, 6, 20, 0]
  - [32, 10, 1.9455175027792404, 2.625897940876352, 0, 3200, 10, 6, 20, 0]
  - [33, 10, 1.901868925006196, 2.9134128674054054, 0, 3300, 11, 6, 20, 0]
  - [34, 10, 1.8916442603333112, 2.7882304484288554, 0, 3400, 10, 6, 20, 0]
  - [35, 10, 2.2638849413558186, 2.9470891759236806, 0, 3500, 8, 6, 20, 0]
  - [36, 10, 2.244285738593767, 3.2300031175047397, 0, 3600, 9, 6, 20, 0]
  - [37, 10, 2.595805036581017, 3.181130314833136, 0, 3700, 10, 6, 20, 0]
  - [38, 10, 2.094530333181064, 3.0746691427270543, 0, 3800, 9, 6, 20, 0]
  - [39, 10, 2.0320562745222306, 3.1775545851349274, 0, 3903, 13, 6, 20, 0]
  - [40, 10, 2.272634264103767, 3.060098490797981, 0, 4000, 11, 6, 20, 0]
  - [41, 10, 2.116524783278319, 3.1448117469511137, 0, 4127, 9, 6, 20, 0]
  - [42, 10, 2.178040562027232, 2.980544220215316, 0, 4210, 9, 6, 20, 0]
  - [43, 10, 2.3325823567043567, 3.13855641790173, 0, 4310, 9, 6, 20, 0]
  - [44, 10, 1.9580096129434623, 3.0117931036878227, 0, 4409, 11, 6, 20, 0]
  - [45, 10, 2.3278227432105574, 3.0770129673443654, 0, 4508, 11, 6, 20, 0]
  - [46, 10, 2.16156430182145, 2.9938019659577195, 0, 4607, 13, 6, 20, 0]
  - [47, 10, 2.8989740389952066, 3.1995243670850644, 0, 4706, 12, 6, 20, 0]
  - [48, 10, 2.676235689184671, 3.287684234673379, 0, 4800, 12, 6, 20, 0]
  - [49, 10, 2.425246247516549, 3.1368594641694694, 0, 4900, 13, 6, 20, 0]
  - [50, 10, 2.1321818454508437, 3.3212443989054212, 0, 5000, 12, 6, 20, 0]
  - [51, 10, 2.3135791834106083, 3.0418199061303035, 0, 5100, 11, 6, 20, 0]
  - [52, 10, 2.371653960719378, 3.031939057034488, 0, 5200, 10, 6, 20, 0]
  - [53, 10, 2.4836833910032645, 3.096048732364057, 0, 5300, 9, 6, 20, 0]
  - [54, 10, 2.4344578457586876, 3.146596840925248, 0, 5400, 9, 6, 20, 0]
  - [55, 10, 2.371924535385114, 2.9481364011645703, 0, 5500, 11, 6, 20, 0]
  - [56, 10, 1.8875842443737512, 2.6609609465471835, 0, 5600, 10, 6, 20, 0]
  - [57, 10, 1.577074954089387, 2.66235034997488, 0, 5700, 10, 6, 20, 0]
  - [58, 10, 2.1552015838182474, 2.9776538473757888, 0, 5800, 11, 6, 20, 0]
  - [59, 10, 1.8923884064914909, 2.583784767045387, 0, 5900, 13, 6, 20, 0]
  - [60, 10, 1.7544349559321057, 2.56482072338764, 0, 6000, 13, 6, 20, 0]
  - [61, 10, 1.7722971309432203, 2.5453299787734385, 0, 6100, 13, 6, 20, 0]
  - [62, 10, 2.1201617617496704, 2.6710434610498632, 0, 6200, 11, 6, 20, 0]
  - [63, 10, 2.654009378577714, 3.188908385076463, 0, 6300, 12, 6, 20, 0]
  - [64, 10, 1.5695250283908322, 2.6075355539049565, 0, 6400, 12, 6, 20, 0]
  - [65, 10, 2.6810014754153384, 3.1833668428753588, 0, 6500, 11, 6, 20, 0]
  - [66, 10, 2.261320975442529, 2.6382097272165894, 0, 6600, 8, 6, 20, 0]
  - [67, 10, 2.2963894503356097, 2.7603279319171703, 0, 6700, 8, 6, 20, 0]
  - [68, 10, 2.205197314252995, 2.821836587976021, 0, 6800, 9, 6, 20, 0]
  - [69, 10, 1.771975374336784, 2.4574632163622248, 0, 6983, 8, 6, 20, 0]
  - [70, 10, 1.8786957563810527, 2.645358878916105, 0, 7081, 9, 6, 20, 0]
  - [71, 10, 1.6363252613517192, 2.505759032492822, 0, 7162, 10, 6, 20, 0]
  - [72, 10, 1.5780917508183037, 2.4974710240058298, 0, 7262, 13, 6, 20, 0]
  - [73, 10, 1.8618161375317184, 2.6488122127098173, 0, 7328, 13, 6, 20, 0]
  - [74, 10, 1.875139077317559, 2.6093756708171743, 0, 7461, 12, 6, 20, 0]
  - [75, 10, 1.6916084571381003, 2.5777002918142764, 0, 7560, 8, 6, 20, 0]
  - [76, 10, 1.999362503873366, 2.6933011977045256, 0, 7664, 9, 6, 20, 0]
  - [77, 10, 2.168063068609626, 2.8228371392561478, 0, 7754, 10, 6, 20, 0]
  - [78, 10, 1.9773228738216622, 2.6169296054500135, 0, 7845, 10, 6, 20, 0]
  - [79, 10, 2.3859685280368685, 2.6295494825661714, 0, 7946, 11, 6, 20, 0]
  - [80, 10, 1.6735567496516393, 2.5392481918738183, 0, 8040, 13, 6, 20, 0]
  - [81, 10, 2.3510619947090605, 2.7532297865315063, 0, 8128, 9, 6, 20, 0]
  - [82, 10, 1.9112492235123346, 2.549751725450141, 0, 8251, 10, 6, 20, 0]
  - [83, 10, 2.168560487638223, 2.751632347990848, 0, 8335, 9, 6, 20, 0]
  - [84, 10, 2.368600324013124, 2.8965160961757817, 0, 8442, 9, 6, 20, 0]
  - [85, 10, 2.51362269071987, 2.9953937483247337, 0, 8546, 11, 6, 20.01, 0.01]
  - [86, 10, 2.247859630896096, 2.9192453641033187, 0, 8634, 8, 6, 20, 0]
  - [87, 10, 2.11648797586182, 2.890598826601439, 0, 8724, 10, 6, 20, 0]
  - [88, 10, 1.9781138787331276, 2.8633910147029944, 0, 8827, 12, 6, 20, 0]
  - [89, 10, 2.2065815581423154, 3.0557564465788447, 0, 8928, 8, 6, 20, 0]
  - [90, 10, 2.3668241042293277, 3.0708464261612587, 0, 9026, 11, 6, 20, 0]
  - [91, 10, 2.1577020919286753, 3.059932219256274, 0, 9113, 10, 6, 20, 0]
  - [92, 10, 2.164979599678979, 2.974158173569967, 0, 9221, 10, 6, 20, 0]
  - [93, 10, 1.9967446129087316, 2.9533502938170293, 0, 9305, 9, 6, 20, 0]
  - [94, 10, 2.6085024888702497, 3.0853314572109, 0, 9405, 11, 6, 20, 0]
  - [95, 10, 2.589727084552243, 3.317257288457469, 0, 9505, 9, 6, 20, 0]
  - [96, 10, 2.320541912269882, 3.2141805592132546, 0, 9603, 9, 6, 20, 0]
  - [97, 10, 2.5689755589433916, 3.334000862169722, 0, 9712, 11, 6, 20, 0]
  - [98, 10, 2.3672659076779174, 3.303437324698855, 0, 9808, 12, 6, 20, 0]
  - [99, 10, 2.414563112405003, 3.083322414595445, 0, 9908, 10, 6, 20, 0]
# checksum fbbb7454d7ba336b
