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

rng: 5939241043177426986 4688929415100030633 10050111996784723232 12615630582673810919 15936569280164175299 3752829266630393631 15919161416670566462 5898711790553195670 6783452597061444833 16449309670184528854 9439979588704683965 12610506413669584886 18086843746693282692 11496002030439231473 3740718541149365057 18205851771468493842 9626089229908311723 12288034588736053827 10315701646213109901 1166955086342059691 9009044686800115300 15973517987245660401 12012936762731683260 146063947609130872 14155974681687012429 5107323709640977026 5814334509233223192 1004452654722987999 16545571821146473255 9249492582442680507 15061345227140177790 14781074700638598816 584147640904467103 17391353031103442074 18215094043510994773 188993399479246378 6848781361037751663 15124673156928765398 14833792235500454142 13116930394897182 15449035120525027989 15833290655437373936 1492961475084647913 9783730202721384988 11458969183323967813 3682070734983224697 2000718361824386237 9327042882019273312 6438246702691225848 10561892625751512179 8154192405585918595 1694423076371281242 3584379407278003845 14392637040527647001 10935198337411198645 16323500691631855935 2659277788921137971 14920634201290075606 9526479400497015041 8612863166042413157 14356570495610065305 7237594240486928002 13470885584497008590 8848661735118817160 245024766489736780 3239806270501792742 8103986425977432572 15135440529770657829 7586452644942928210 1435254728635009083 9239229895315029054 10191974468528478760 10917767282474765937 8431376835645921748 14583607090879706496 717485013420167691 8452005354186969416 2520378645281232481 7443142288386140788 1113399293758735695 6803049677688853632 18054347104592530258 386799310876276148 11736442379589206638 5405946061740140824 1186617466080737304 15109532294725812303 16058129263503818401 9438682362621624801 11016019944874608768 16205787645015873075 1410578121459913835 14542455734518320857 8502782883665998044 3448197809358279344 15550681562341014263 17035177527780408237 9841334951523118683 5902919353810113704 8774118591022551116 7291204745867731098 12600027978042664286 12984447834640791931 12530812820427884449 10940047748046498740 17058117872799908640 4298200295510050628 17458813073389497004 15394830327700409561 8687629855695619058 4758994990506430652 1313982176508191898 17640578766708476293 15697085854219065815 7003585113885067238 12763328108857038202 13304380931580429338 581017406901169805 6879624114102759499 4534460614380137598 6042589257335305859 1246981479821578950 1080311875868214207 4693547794005798770 2620686636413318792 18315838024971553146 13185340729506119257 13275385099611489457 5763271746514292938 13009361215007533451 5899633798478913141 262775145443689077 17853549191524571104 15636378561537716273 4176578451826810964 14579146209541103689 6721966163822110634 2189445621840680430 17985506608539127737 17690636424930183156 13437944043964045692 13297112218633526001 969648928637022696 9710725795613244968 9644658457680800193 2470913642969443953 16883051186619948110 15689428953495799019 1474393862592689301 573895185862445616 7681812689277059309 2633331469655794231 9959243190475083323 8875638572472182291 9797435995999095582 5651133539168451112 9314204888294319731 17914357133443162255 9527171255322553293 6693163232913063403 7486765387465008297 7376025440473787161 7010405256807654953 3234148005395287014 6839808246197259806 3942611475185794455 17455061896035190158 14651745648370891123 5146389912103936018 8598385717643333285 15058154206313623206 13979332864964746891 3984143711783179018 13053304704174360616 18175879260724451181 9467634384173113778 10777042271065759360 3582538277072828175 10392469945901531137 9012814653197046147 11839399391122118249 626664709468010591 2943272274710563457 12233993595771301028 3757536826488269144 8548765431925392903 7391878104591173915 5844773056657209088 4040341436218707749 12647128883967358298 7439507110150402987 1615492049966760488 4570073038244940166 14780095898606044584 1097897309242587411 12037529366690095383 8367649738297952178 13573134819297211617 15056145454112009696 11403104457000020730 9227242351797679821 606063691002659558 12005768506693493830 16453656517844128050 8156819544126319529 10052332291640330502 12633268345598865809 16378407262777770340 2491733028152487544 11729533034837377432 10312451677567174120 7020175603541829982 12033419562987263171 5096578831535813615 9800457710496877582 8700946992741093724 2264362769949824108 4009175433554556094 14095016623436752166 2989644991049672783 12638862133536981397 4312255897668736917 3772852846326281913 15655864075068908865 14635595020237568747 2387965493617458192 8110401877553610190 1443814294939119250 2554857938746342004 9812867619277840826 14514040489973786404 1917967530180172324 2015076702559748050 10393562986269004037 1989016710168317606 8128404058133580144 18432391862391204262 17900003826108930036 5250247737124451665 3892274712851747157 12028920991664753660 17979912063662208629 2877277659936179841 14099439006843264380 7255227404056989278 6181076089058771542 4282699395386481229 7683463322416981538 16414267449275520276 12316879675586085960 2639620637511697022 5670008200324082604 4589388650576804165 1387894013137605013 12823115344090094942 15321128935130231435 5916408169388144600 9946437532922582248 1924774003832185494 12732836190733030452 5566410677651289381 10339529977940155864 17522612280665061583 8923538187950405161 1915266906493965662 13361247477933926176 10472319468115410605 3921995993335764487 6008769747374500670 3846337963575532695 2885305052242640935 9213358293520406626 9282866814632697084 595499342251208752 624992179936659656 16672194883185963884 4137764948512313801 15979818568685424571 3694597284130013552 14350197964708427154 16877473364591854729 7720221934146729139 7798985541343573277 4097034888742541348 9529933043073701319 12777142403265609821 14752613481953427214 5729040609690253797 1421268676389567798 3693171816430560041 2974135533765052246 6126588297059186359 12775019416476198484 9607017048460477101 14852954572720224866 12997332915055012044 12386172257095869892 5435153713772511850 107526489146534242 4062403612874971871 1540032500311150411 6865247437866444210 16152253506379100268 2081984060178333796 14843006818254703271 13963939369203293561 12049118280056262676 12081662483811313500 4775328145629663886 7968977522261382006 3545604742943391869 4887339443984208445 143
next_genome_id: 10100
next_species_id: 230
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [1, 13, 28], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 12, 26], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [9, 7, 21], [10, 7, 23], [11, 7, 25], [12, 8, 27], [13, 5, 29]]
  splits: [[1, 5, 13], [1, 7, 11], [2, 8, 12], [3, 7, 9], [4, 7, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9655756367911089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.81000506266693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4130442743703886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20466764626956757, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3650950925008869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10001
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
      - {innovation: 0, source: 0, target: 5, weight: -1.3598713654664536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5887274261718277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1881742322774342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25493801567595753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.620623634584364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8156669436460673, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9285778323607168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07579681947063814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007085541117660854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5662043300979903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1679132515085033, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.03689161656182571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3016987521824178, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.357979387829439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8369835540670539, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6156543876864027, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.052360877213349255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33322231576250017, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8950535208398449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8467123651669999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8475824605483454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.529062381411497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1513745275543474, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7309981231501802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19153779173438565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6067557903176954, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23363110773719553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3256278777235715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1885524333662563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8420478536936993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931478102357865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7961033654414345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.128151802116754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3542140936797504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5726117956226467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16089392818598114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7285668440966806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.529062381411497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18515127265699438, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3906853146691648, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7309981231501802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9064837540512225, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5450156024230814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7343310783843042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6693135538242979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3061848135403384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6898407058065019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.879817942464768, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5950949741688061, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3563802132876463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.562939546219732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5986808388633444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5029252541141376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7044383104166858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6091494979678671, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11577130853706846, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7207699168450374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6856070087749391, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4265816051049657, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.009760231127560304, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7590694659424106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.543207856018483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4066034049364813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6156543876864027, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8107783367776029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4338628615249536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.587749602815617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6331005506271139, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1233004211591133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4159177876440865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04095741030170569, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.30530548828934034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.630848655377013, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3650950925008869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8420478536936993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.508461298365243, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.557928402432725, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3563802132876463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.845857686409464, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1881742322774342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9194921647344325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3292458682163641, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7044383104166858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1026133299977026, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42050256713603296, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2501051774242017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3853824701146587, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.696147849940059, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0711647207196537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8420478536936993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6802231032883324, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2228056489808301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4902113668180959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.81000506266693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5922767488377312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6948233188625603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.832484322518341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1336734415050675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6161117109102682, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9725982066913619, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4237522563156209, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7427866043694829, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4413755704038863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.814857003682806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7590694659424106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39466801854384337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7349471655454697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.780331813548167, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2264794285133052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3204837062219317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.844117238043107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7570581218779117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10703434953456196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.761663922952769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8977660309287091, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2979770792351655, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9931804421393918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4413755704038863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7150028327403957, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7590694659424106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39466801854384337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6156543876864027, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7545405956210967, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8300445487162806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7726900869936939, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3896210937488753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.620623634584364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8156669436460673, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8244939238029195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1336734415050675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.30400130317032953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1986949418928068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7427866043694829, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4121674958643906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4088266285018611, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5635952874711818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3187912103034499, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20551363410252768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5563615071831287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.003990549798190524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.844117238043107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.761663922952769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7200680051713567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26799075552435525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32603186265356926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8092040848291215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5404804053603667, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.051512446230192244, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.02280782746067822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36232086792040313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4446944893414928, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.032950559915376765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5563615071831287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.641713048982705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.844117238043107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41544153213702023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6804714947984767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8475824605483454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.761663922952769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1520635555476637, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34184357126936177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.35061980047580366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.03499809654272, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.016789123969101, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.357979387829439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36232086792040313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.466789220164343, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2228056489808301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7501300867692527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48447176450199503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.229443331938431, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5059774215098558, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0832514022931359, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6948233188625603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9384533592505016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1336734415050675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9725982066913619, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2461331947796743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7427866043694829, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4088266285018611, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5085173754517243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.368977103733139, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.557928402432725, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49493575495174624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09214623303917913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25952628286864987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0660059834743039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0661371437059814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.620623634584364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7968919755776264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1026133299977026, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007085541117660854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1682290340385528, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4937666899453452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.350083556426986, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8313344506300597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8420478536936993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2449003320772778, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.054562058556226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3563802132876463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1881742322774342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7225309552925578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41053638108459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7044383104166858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2682134107603227, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5140089853502974, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5662043300979903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6855193670293793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8282736332734526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.696147849940059, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8275623887405268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7590694659424106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6930819282805233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2293892361347076, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5447552815981274, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3563802132876463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4902113668180959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6646842140851563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9375340209114096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.548996716257066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1428641840465426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3861992342803059, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.79418581992898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8977660309287091, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4732725820664827, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7858800576820197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9121821457587089, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4523199727932952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4413755704038863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5593758057870881, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7590694659424106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39466801854384337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06402178313824758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6156543876864027, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34942001333849143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4902113668180959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3204837062219317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0794059933444196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7570581218779117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10703434953456196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3861992342803059, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1233004211591133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8977660309287091, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6602208220906658, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.19730561297324, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1877418487657456, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4413755704038863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7150028327403957, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7590694659424106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0018254271077848827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06402178313824758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6156543876864027, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18605695424006963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48447176450199503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.81000506266693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.017956389690997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6948233188625603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.983182680519693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.597981136574109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1336734415050675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09350111139116203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9725982066913619, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0057112508487516, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7427866043694829, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9534348449847766, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3229776933440281, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6802231032883324, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1881742322774342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7825423545259483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7570581218779117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7352365653389414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23373190916241393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7044383104166858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07579681947063814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3733303256403026, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8275623887405268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.543207856018483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6156543876864027, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8107783367776029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.128151802116754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0621824118862806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5893873779580543, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19241555166709728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6437219998627531, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1691579608095057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007085541117660854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9200726291537282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.183389906072557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3405950548998766, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5520496535446824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4750839745180055, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4633533530584244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24371331853526337, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5563615071831287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3204837062219317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9375340209114096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10703434953456196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3861992342803059, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.912880873376968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8977660309287091, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9669411269606039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7002963273671776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.128410235755488, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.021260697473264978, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.35412300907531924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.02280782746067822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36232086792040313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06402178313824758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6156543876864027, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931478102357865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7961033654414345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.128151802116754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0621824118862806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5726117956226467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1714434501998795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7860816732596986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.604915384040001, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1158146064693959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7317339966017774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7205662967985915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5450156024230814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6544315092963493, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4088266285018611, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2069850965123807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14973375593045557, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.348870811713567, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3664589780780001, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3037961719206399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31229377395161184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36968848126876186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8782443010084451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.098906074242305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7218887640078597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.761663922952769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5866130462688468, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26799075552435525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7309981231501802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7074388684254183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6713380735309367, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4044682320944473, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.27431040887290414, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.21823159492775424, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.29719574223566836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8905311196174075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8107783367776029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1493749087730709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8950535208398449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8467123651669999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7236411121568787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.37212537226096704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1233004211591133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1513745275543474, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04095741030170569, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7705334295369113, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7990021913649644, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9257743016506346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4791193004557447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0825107574961021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8420478536936993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6524483640642811, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7683145156379292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7961033654414345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33322231576250017, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9453594780538792, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36968848126876186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.620623634584364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7066692600063496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8106017953112293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7041810757813355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007085541117660854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7309981231501802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1682290340385528, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4937666899453452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.715294723028084, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05151583349748301, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.357979387829439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8369835540670539, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2228056489808301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48447176450199503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07049126974945047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5725239527606225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.00513320296611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8827846421543255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1336734415050675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10993801019262305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9725982066913619, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9931804421393918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7427866043694829, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4701546441197636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5085173754517243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.655144444852252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6307180874438942, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.557928402432725, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8950535208398449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5292145652274156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26605005102691676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1233004211591133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1026133299977026, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.05099201931603048, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8772727505271052, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9257743016506346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3256278777235715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3171585813755975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6102904820492454, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6524483640642811, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21597682744973618, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48447176450199503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.81000506266693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20888221663079082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6948233188625603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2108927750955736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1336734415050675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9725982066913619, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0057112508487516, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7427866043694829, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5637215547973596, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5085173754517243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413564133996198, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5316776080715581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.368977103733139, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8107783367776029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.81000506266693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8467123651669999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5848642165785578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26605005102691676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1233004211591133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20466764626956757, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04095741030170569, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6737844513543525, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9257743016506346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3256278777235715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27966784983479953, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8420478536936993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2228056489808301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5087570313529004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1613162307195077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4195759102546437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9375340209114096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07257610139491069, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4159036960699893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8977660309287091, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10993801019262305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9200726291537282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3223278321662377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4701546441197636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5085173754517243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18238389228947516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28658977730828405, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6877707882877926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3288511323239216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1918497107051154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1285506010522441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5726117956226467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5375556496236866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0720572690481154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8156669436460673, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6020165172679803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.054849329045193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007085541117660854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12950201913367151, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.010079064033608254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5086168179545418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7343310783843042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3016987521824178, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2069850965123807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05242801675032782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.603458902059429, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4698290178690133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48447176450199503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.81000506266693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.844117238043107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27454863130957285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6948233188625603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7761232533466954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9384533592505016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1336734415050675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0057112508487516, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4088266285018611, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3414704640736516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.341409784431348, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.368977103733139, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48447176450199503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1881742322774342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7570581218779117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7044383104166858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07579681947063814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5662043300979903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0057112508487516, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.509616964498159, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.696147849940059, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4088266285018611, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7590694659424106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6156543876864027, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9655756367911089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8502612549974077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4130442743703886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0462814009522146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20466764626956757, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6001655624824588, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.93128952236963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.044479497022575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9464164242477717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9837765423191371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3380062185310029, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5533872846305268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6948233188625603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7873410911742513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7427866043694829, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3650950925008869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0207670551692822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2228056489808301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3563802132876463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48447176450199503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3204837062219317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9375340209114096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6948233188625603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3861992342803059, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1556989889759826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3821616523447382, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9608360229670865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9931804421393918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4413755704038863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7150028327403957, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5085173754517243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39466801854384337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.499784445955823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9817623446835184, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.052360877213349255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.746887863189478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4902113668180959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.641713048982705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36968848126876186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28678356666619237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.524996190544414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2124654685036296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7041810757813355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10993801019262305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9501910700325615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9931804421393918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7343310783843042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.776486453045339, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.357979387829439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6898407058065019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06402178313824758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0753053169949394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31229377395161184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06446225935924393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.496624191004202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7972588491433266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7200680051713567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26799075552435525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11176467248526012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09887592674155382, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2231323432977705, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06331284182727259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.057346144778398944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4807487154187764, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31846317062192425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9263640455590656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4774238953324317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8999780839862431, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19241555166709728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7860816732596986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4498194357613127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.074387068135282, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0222153588635683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36789700828595995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.045662172269692686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19641685310924908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9946846557785378, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6178164546295004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3520053321531489, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4665440065024362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14973375593045557, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3710869033263031, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18605695424006963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08021163712942056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0014541543585891367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.072342408520824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0222153588635683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17760539895616595, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0961410391384125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38855345361933696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6531421901579002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3548008545710076, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4993229388317917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3520053321531489, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9034551196904977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4066034049364813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6802231032883324, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18605695424006963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1881742322774342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43903382689161463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8560731703814795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09799827527416838, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7402897523654246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5920092842054326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42050256713603296, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5662043300979903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7988496924623596, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6178164546295004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7590694659424106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2704372870822416, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4066034049364813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5251094412749513, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0248447631226618, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7961033654414345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0621824118862806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19241555166709728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4130442743703886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14092127438751323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.050622128404965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12950201913367151, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.010079064033608254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5450156024230814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3650950925008869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8800081191445002, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05242801675032782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4310885702080873, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2228056489808301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0753538475921548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48447176450199503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6361474982151437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2618527928745693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6948233188625603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2275086361539749, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9384533592505016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1336734415050675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9725982066913619, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0057112508487516, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7427866043694829, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4088266285018611, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0231545214837658, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3023928710685244, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0477522323191706, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8107783367776029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07502669366651493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25952628286864987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8467123651669999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04903063550192077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9194921647344325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7609334977392345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1026133299977026, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.192836984152847, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4111537595485826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5254789784972619, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16533340318818465, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8420478536936993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2449003320772778, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4571568180465748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1881742322774342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1527851928741908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8803920295857508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18299098110167122, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7111423972622553, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19306617156091302, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42050256713603296, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5662043300979903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19153779173438565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6586376498347124, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16533340318818465, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9485680706091415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4633533530584244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5168845666435846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7201510526809567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2593922381688374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9453594780538792, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25493801567595753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6797447803232481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0630753821120411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.055631402167969385, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4937666899453452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3650950925008869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5483668540078297, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2936628488414357, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3892370683443407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49493575495174624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1832420450361174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47326410443582057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9194921647344325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7609334977392345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.529062381411497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1026133299977026, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7309981231501802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30475901086116886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5450156024230814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.152487191166179, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14503160383314553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6488472722071337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8420478536936993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2449003320772778, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6802231032883324, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6935795054527982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3647499787884838, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5563615071831287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3080509250601492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9204947916246149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8554618913835754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2606966987586168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26799075552435525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1555211969001504, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32603186265356926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5395073278133573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5426707655754139, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4701546441197636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5085173754517243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36232086792040313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3563802132876463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8278932099097767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.694125494340319, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.819962326895032, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5897281889043754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7285668440966806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.074387068135282, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1158146064693959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3427847441933016, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.010079064033608254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0568322494053877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.696147849940059, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8275623887405268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2069850965123807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3456550639781635, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14973375593045557, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6156543876864027, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3483976293446708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5157359343245668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31229377395161184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.017956389690997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1578606595392966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.873822147480991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1513745275543474, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04095741030170569, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8772727505271052, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6178164546295004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3256278777235715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3520053321531489, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2704372870822416, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6524483640642811, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8725022959709369, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49493575495174624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1162769876482922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25952628286864987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0660059834743039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2328596706555266, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7609334977392345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.429455324525425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.054849329045193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4808548464607228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4937666899453452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05172564200700058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.357979387829439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2449003320772778, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25952628286864987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.844117238043107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9194921647344325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5195857173903458, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1026133299977026, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26799075552435525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3631050633229498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.282378547328949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20814788753965507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.02280782746067822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8420478536936993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2449003320772778, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.65096338994397, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2228056489808301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5563615071831287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31229377395161184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22174638865544283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6948233188625603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.761663922952769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0853375207369809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26799075552435525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9725982066913619, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0057112508487516, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.776094804119851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.02280782746067822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2462173926874047, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2228056489808301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48447176450199503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8950535208398449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.458015511288886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3268782513576267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9619737805985857, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1623089355047066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04095741030170569, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7427866043694829, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9666192479553467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.07828989239865, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5085173754517243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8420478536936993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6524483640642811, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.368977103733139, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5563615071831287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.175678328278268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19996092137809265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0465379195497007, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26799075552435525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6500063812891542, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6412866840169502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.02280782746067822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36232086792040313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2449003320772778, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4446944893414928, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.366392926064981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3563802132876463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5283457621845802, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25952628286864987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18522134011211389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46852093081748314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7609334977392345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1063378077740562, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.49709886596225533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2505361070847594, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7590694659424106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.543207856018483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2449003320772778, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6156543876864027, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2688447648117046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5098424686021905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3204837062219317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7567435649583143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7570581218779117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10703434953456196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3861992342803059, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3666796782431496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8884699056646137, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9669411269606039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5185908411943949, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.016779574785972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4413755704038863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7150028327403957, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7590694659424106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39466801854384337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.456640503578133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6156543876864027, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.557928402432725, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1613162307195077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4195759102546437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2925495470313674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9194921647344325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7609334977392345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6576148551354737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5900468613270906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.29555474134643245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19153779173438565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6500063812891542, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6586376498347124, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16533340318818465, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8420478536936993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2449003320772778, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6802231032883324, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6877707882877926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5289511465620043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8950535208398449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0660059834743039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.620623634584364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26605005102691676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8946860066160978, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.105781314635094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04095741030170569, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.30400130317032953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1682290340385528, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4937666899453452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9257743016506346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3256278777235715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0825107574961021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7385274205460599, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931478102357865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7961033654414345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48447176450199503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0621824118862806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12053151592893685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7860816732596986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9384533592505016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1336734415050675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12950201913367151, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.010079064033608254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2804614905557448, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6693135538242979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5085173754517243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05242801675032782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14973375593045557, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4310885702080873, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5563615071831287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31229377395161184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18467908143053835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7607180882251303, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.359421667545525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7200680051713567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26799075552435525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.35428888032720635, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.503589344066794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4943274646069147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36232086792040313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5742637070861556, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9655756367911089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18605695424006963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2671548232089835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33304842664427303, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0700764161019503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0222153588635683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.412745107890252, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4313352320924345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6178164546295004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3650950925008869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18258209422459515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.016993360918013733, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5641759956053412, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931478102357865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6923865740648196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0621824118862806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19241555166709728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7860816732596986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7285668440966806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.074387068135282, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1158146064693959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12950201913367151, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7842793168283535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2492082943886164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9595043888572536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36299932507371635, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4833661822945331, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6802231032883324, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.052360877213349255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1613162307195077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6269438660198465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36968848126876186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41444338989760376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.529062381411497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8676209329488357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7309981231501802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19153779173438565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7343310783843042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6586376498347124, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.357979387829439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6898407058065019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0298280323870745, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8107783367776029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5117167448300854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1613162307195077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1069372635457615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1129344342966947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8903384323502024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18537960761652655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1691579608095057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007085541117660854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9200726291537282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19153779173438565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6586376498347124, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5564893429405107, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.392318979881147, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7101592567723204, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8107783367776029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5157359343245668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8818720765597693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.844117238043107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21364542815693666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.761663922952769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5530982162002295, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26799075552435525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1172194887061613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5344733160599943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1630073854720171, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8420478536936993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8541183139852107, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4446944893414928, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.17651365175192035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49493575495174624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1347706970628404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8950535208398449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8467123651669999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9194921647344325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2546554757946751, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.451186670631642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1026133299977026, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04095741030170569, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8772727505271052, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3171585813755975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8420478536936993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2449003320772778, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1861562385478222, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8107783367776029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2593922381688374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0326640811081573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8467123651669999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7236411121568787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26605005102691676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.054849329045193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007085541117660854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.30400130317032953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20520076469442194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4937666899453452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3256278777235715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.357979387829439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8369835540670539, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6877707882877926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7292447007841653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6463894180897225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11174444931743294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0660059834743039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7426563926549311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02060151306770508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.597981136574109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0222153588635683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.412745107890252, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1682290340385528, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4937666899453452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6178164546295004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3016987521824178, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.357979387829439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5766280211951372, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4066034049364813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5302816031456707, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5145482374863499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.746887863189478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2510263066854606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9488198613566061, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9375340209114096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5249765717097354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.00513320296611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8837333943624022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2375901237010538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.774349012260811, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10993801019262305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9725982066913619, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.883150909484161, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2844136612478145, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5426707655754139, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4701546441197636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5085173754517243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9637260482843206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06402178313824758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5891845095632962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5157359343245668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4195759102546437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8467123651669999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7236411121568787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26605005102691676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1233004211591133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1513745275543474, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007085541117660854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9200726291537282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03715807584004599, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8772727505271052, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3256278777235715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16533340318818465, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8420478536936993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6524483640642811, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8107783367776029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1613162307195077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4195759102546437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18984321071936283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3866248099783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11670007681434091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1691579608095057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007085541117660854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8200121957416111, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19153779173438565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6586376498347124, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16533340318818465, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.392318979881147, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4633533530584244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5937249390932554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3563802132876463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9155318107408875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3204837062219317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9375340209114096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7570581218779117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10703434953456196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3861992342803059, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1233004211591133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8977660309287091, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9669411269606039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5185908411943949, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9931804421393918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4413755704038863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7150028327403957, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7590694659424106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39466801854384337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06402178313824758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6156543876864027, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8107783367776029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5157359343245668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07320143495776665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8467123651669999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7236411121568787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26605005102691676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1233004211591133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1691579608095057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007085541117660854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4963625737139476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19153779173438565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5478648726453819, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9257743016506346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3256278777235715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16533340318818465, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.392318979881147, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.599218829791707, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6736420938013024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1438634610480505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5563615071831287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31229377395161184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.844117238043107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.466670567766309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4477402447534955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.146240491964769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7200680051713567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26799075552435525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32603186265356926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14585658806842935, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36232086792040313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5111787392017557, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4446944893414928, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3563802132876463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6172414771289199, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1881742322774342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.844117238043107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7127553799521444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9748673775292458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7044383104166858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07579681947063814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26799075552435525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3199498429111434, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8832061001182319, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.543207856018483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6156543876864027, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18605695424006963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31229377395161184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9031760302050199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.838043413412775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0222153588635683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.412745107890252, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1573130605487396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3520053321531489, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2704372870822416, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8470001059673522, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6802231032883324, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6877707882877926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6011530797896185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3828104664974443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0660059834743039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2839063172917935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6444421190197098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8156669436460673, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.054849329045193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007085541117660854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.30400130317032953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.476043343857915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4937666899453452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3016987521824178, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.225630020950023, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.504168742816418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.430969642768666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6720086579275427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3080509250601492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9375340209114096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28678356666619237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2124654685036296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8977660309287091, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26799075552435525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0108873290788642, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9931804421393918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.02280782746067822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36232086792040313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06402178313824758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4446944893414928, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.527379109614475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5626496386759455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31229377395161184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.844117238043107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5312024285176579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5251252073862087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7200680051713567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7382685455896292, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32603186265356926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6433741190532216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4088266285018611, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.02280782746067822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4446944893414928, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8107783367776029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.630344462966329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5157359343245668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8950535208398449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8467123651669999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.015082281040058154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11670007681434091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1691579608095057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007085541117660854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19153779173438565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9257743016506346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3256278777235715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0825107574961021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20769619755667248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.36208457934117355, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8107783367776029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1613162307195077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4195759102546437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8467123651669999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5464297505486577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11670007681434091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1691579608095057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7293034699119907, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9204767636023553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19153779173438565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2462100248373393, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7053572171310935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16533340318818465, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.392318979881147, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4633533530584244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5058421625063598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7961033654414345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.128151802116754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0621824118862806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45955768569209915, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19241555166709728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.878689106802951, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7285668440966806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7199947583555923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1158146064693959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.010079064033608254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5450156024230814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9025660354956154, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2069850965123807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8420478536936993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14973375593045557, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6802231032883324, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8107783367776029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3563802132876463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4902113668180959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3204837062219317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9375340209114096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6820635354645296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1233004211591133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1691579608095057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007085541117660854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.28295826151316805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.687445840316924, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5772431149923838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4413755704038863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6586376498347124, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7590694659424106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.392318979881147, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4633533530584244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6156543876864027, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4870710282265747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7879598066283546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6474026569836464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.529062381411497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7041810757813355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.853065414381678, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19153779173438565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7343310783843042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.87038339096535, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0762732007647093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34550021302737455, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.643756814340744, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2224765443031157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.746887863189478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6337113637855183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.266613150712655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9375340209114096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7570581218779117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10703434953456196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5740749589695695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.141999930433239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8977660309287091, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6661865914429513, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9725982066913619, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.045752526371790614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6985424246474612, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5426707655754139, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7150028327403957, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7590694659424106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3086396706948485, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06402178313824758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6156543876864027, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6877707882877926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4902113668180959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3204837062219317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0660059834743039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6069882613432289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.620623634584364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9797703125396052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9069343594041683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.054849329045193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9669411269606039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.30400130317032953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9931804421393918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7085747977499994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4413755704038863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3016987521824178, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7590694659424106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8369835540670539, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18605695424006963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4902113668180959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3204837062219317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.635028219993083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0673073950434846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0717715253144264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24693860212742802, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0222153588635683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9669411269606039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9931804421393918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.664402101490409, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4412796202289306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.88942722332222, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2704372870822416, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06402178313824758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6156543876864027, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.052360877213349255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2089407015908469, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33322231576250017, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.641713048982705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36968848126876186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5189976393451783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.761663922952769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7041810757813355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7747304986584567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7309981231501802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19153779173438565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5450156024230814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7343310783843042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9330061305349726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09244665473221492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36232086792040313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.466789220164343, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.052360877213349255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7961033654414345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4902113668180959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5627887386726063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9375340209114096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4389217233277448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.00513320296611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5740749589695695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2124654685036296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7877236733618385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09084018527056847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7309981231501802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9931804421393918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5450156024230814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7343310783843042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.35132085913276034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.357979387829439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3086396706948485, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9409332187829277, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.466789220164343, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9655756367911089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8063314463646547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.81000506266693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5061104706612616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2280949186445549, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4130442743703886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04601404589429925, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.009507420090581128, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5107800738204351, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0701765496129938, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3650950925008869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.02424973319698487, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9795674460843932, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1641006722846379, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3784988727647627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2137510835906444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.641713048982705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9375340209114096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10703434953456196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8475824605483454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.529062381411497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4901104425326012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9669411269606039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.012344217192233109, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19153779173438565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.096907475880232, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7343310783843042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14503160383314553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.357979387829439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1053745895077734, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06402178313824758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6156543876864027, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08471831828430898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6727480329059826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8950535208398449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31020501311043125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7236411121568787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26605005102691676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1233004211591133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1513745275543474, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04095741030170569, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07022394154691236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8772727505271052, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9257743016506346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3256278777235715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0825107574961021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8420478536936993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6524483640642811, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.562263811358162, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.052360877213349255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49493575495174624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1927025432975729, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47614102541483605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9194921647344325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.269657509280504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.529062381411497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7041810757813355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8672281914580071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44393366579663646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5450156024230814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.33099029835338384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14503160383314553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3171585813755975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6898407058065019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2449003320772778, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6949784953144116, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5982048578883221, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31229377395161184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46776076035680686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09656337282159899, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1461618568869225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7200680051713567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32603186265356926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6500063812891542, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.02280782746067822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36232086792040313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4446944893414928, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8107783367776029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1613162307195077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4195759102546437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2245194735722595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9818907668544424, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.639952951618652, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11670007681434091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1691579608095057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007085541117660854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9200726291537282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11234158314097589, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1476861097077817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0454662044929146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2806742796221404, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.392318979881147, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9413397007570454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3563802132876463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9458235187084894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3204837062219317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9375340209114096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7570581218779117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10703434953456196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3861992342803059, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1233004211591133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8977660309287091, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9669411269606039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5185908411943949, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1959392459146816, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4413755704038863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5392557106424465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5733239582085337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5149872130814456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14132407335509758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6156543876864027, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1928129960927452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7961033654414345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.128151802116754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0621824118862806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7891283653582353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19241555166709728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5446353901898262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7285668440966806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.074387068135282, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1158146064693959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7537544363027222, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.010079064033608254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9360409580466191, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7343310783843042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6693135538242979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2069850965123807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05242801675032782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14973375593045557, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4310885702080873, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8107783367776029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3563802132876463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8100936968928036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8467123651669999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7236411121568787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5923041606068226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1233004211591133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.514916260460788, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42050256713603296, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.13141538836947236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.696147849940059, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8275623887405268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7155799865299346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10827669598599077, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6156543876864027, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2228056489808301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18605695424006963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48447176450199503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.81000506266693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.017956389690997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6091158641649682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9618795554791965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1336734415050675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.412745107890252, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9725982066913619, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8083128715288876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6178164546295004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4088266285018611, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5085173754517243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4066034049364813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.368977103733139, enabled: true}
species:
  - id: 18
    best_fitness: 0.6619373337462808
    last_improved: 9
    created: 7
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10070, 10071, 10073, 10074, 10075, 10076, 10078, 10079, 10080, 10081, 10082, 10084, 10085, 10088, 10089, 10090, 10092, 10093, 10094, 10095, 10097, 10098, 10099]
    representative:
      id: 9990
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9931478102357865, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.18605695424006963, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.1441283784863163, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5647404007518804, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9626736015526097, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.271300798478287, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.0222153588635683, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4694932178928487, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.5398297900043652, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.17519540565617572, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.024729179155629888, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.6802231032883324, enabled: true}
  - id: 213
    best_fitness: 0
    last_improved: 96
    created: 96
    members: [10015, 10016, 10035, 10056, 10072, 10083, 10086, 10087, 10096]
    representative:
      id: 9944
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.3957274534073082, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0856279820512171, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7570581218779117, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.003916649892994006, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.315155331866762, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6141442480462804, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.24240105936452308, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.2588538742031447, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5185908411943949, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8387321227899068, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6078873015883755, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.696147849940059, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.1700923850774096, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.7590694659424106, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.543207856018483, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.086151741301151, enabled: true}
  - id: 217
    best_fitness: 0
    last_improved: 97
    created: 97
    members: [10091]
    representative:
      id: 9963
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4864272853281948, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.18605695424006963, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.08960652566054611, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.017956389690997, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6120976378014026, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.3787598343232952, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.271300798478287, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.0222153588635683, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.10165457701759884, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4236454884276297, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6067229138682354, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9090108062555547, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2704372870822416, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.1546930577598182, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.6802231032883324, enabled: true}
  - id: 220
    best_fitness: 0
    last_improved: 97
    created: 97
    members: [10069]
    representative:
      id: 9966
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6795912729306234, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8331020107280154, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.35121425417824437, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7663228645562307, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6027812113053252, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2009072809726804, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.3670274949836108, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.2829208227974821, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5915520119807165, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.18665861126529432, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.054367398173768455, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8387321227899068, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9078438240843151, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.2055538838314992, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.2196634301051774, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9262033788137092, enabled: true}
  - id: 229
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10077]
    representative:
      id: 10077
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.6877707882877926, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6011530797896185, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3828104664974443, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.0660059834743039, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2839063172917935, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6444421190197098, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8156669436460673, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.054849329045193, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.007085541117660854, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.30400130317032953, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.476043343857915, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4937666899453452, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3016987521824178, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.225630020950023, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.504168742816418, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
champion:
  fitness: 0.6619373337462808
  generation: 9
  genome:
    id: 959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9655756367911089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.81000506266693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4130442743703886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20466764626956757, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3650950925008869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
history:
  - [0, 4.918118289159479e-13, 4.918118289159479e-15, 4.8934659119179944e-14, 0, 46, 4, 6, 20, 0]
  - [1, 4.918118289159479e-13, 4.918118289159479e-15, 4.893465911918004e-14, 0, 100, 5, 6, 20, 0]
  - [2, 4.918118289159479e-13, 4.918118289159479e-15, 4.893465911918004e-14, 0, 200, 5, 6, 20, 0]
  - [3, 4.918118289159479e-13, 4.918118289159479e-15, 4.8934659119179963e-14, 0, 340, 7, 6, 20, 0]
  - [4, 4.918118289159479e-13, 4.918118289159479e-15, 4.893465911918004e-14, 0, 400, 9, 6, 20, 0]
  - [5, 4.918118289159479e-13, 4.918118289159479e-15, 4.893465911918004e-14, 0, 500, 9, 6, 20, 0]
  - [6, 4.918118289159479e-13, 4.918118289159479e-15, 4.893465911918004e-14, 0, 600, 12, 6, 20, 0]
  - [7, 4.918118289159479e-13, 4.918118289159479e-15, 4.893465911918002e-14, 0, 709, 14, 6, 20, 0]
  - [8, 4.918118289159479e-13, 4.918118289159479e-15, 4.893465911918004e-14, 0, 800, 15, 6, 20, 0]
  - [9, 0.6619373337462808, 0.006619373337467727, 0.06586193312293963, 0, 959, 14, 6, 20, 0]
  - [10, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 1000, 1, 6, 20, 0]
  - [11, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 1100, 1, 6, 20, 0]
  - [12, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 1200, 1, 6, 20, 0]
  - [13, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 1300, 4, 6, 20, 0]
  - [14, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 1400, 2, 6, 20, 0]
  - [15, 0.6619373337462808, 0.006619396698589052, 0.0658619307754686, 0, 1500, 3, 6, 20, 0]
  - [16, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 1600, 5, 6, 20, 0]
  - [17, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 1700, 6, 6, 20, 0]
  - [18, 0.6619373337462808, 0.006619582418425923, 0.0658619121423641, 0, 1800, 7, 6, 20.01, 0.01]
  - [19, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 1900, 7, 6, 20.04, 0.07]
  - [20, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 2000, 3, 6, 20, 0]
  - [21, 0.6619373337462808, 0.010377405798714106, 0.07540690011492314, 0, 2100, 5, 6, 20, 0]
  - [22, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 2200, 7, 6, 20, 0]
  - [23, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 2300, 8, 6, 20, 0]
  - [24, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 2400, 5, 6, 20, 0]
  - [25, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 2500, 7, 6, 20, 0]
  - [26, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 2600, 4, 6, 20, 0]
  - [27, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 2700, 11, 6, 20.01, 0.01]
  - [28, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 2800, 2, 6, 20.01, 0.01]
  - [29, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 2900, 4, 6, 20, 0]
  - [30, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 3000, 2, 6, 20, 0]
  - [31, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 3100, 6, 6, 20, 0]
  - [32, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 3200, 8, 6, 20, 0]
  - [33, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 3300, 5, 6, 20, 0]
  - [34, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 3400, 10, 6, 20, 0]
  - [35, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 3500, 12, 6, 20, 0]
  - [36, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 3600, 5, 6, 20, 0]
  - [37, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 3700, 10, 6, 20, 0]
  - [38, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 3800, 4, 6, 20, 0]
  - [39, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 3900, 6, 6, 20, 0]
  - [40, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 4000, 5, 6, 20, 0]
  - [41, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 4100, 5, 6, 20, 0]
  - [42, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 4200, 8, 6, 20, 0]
  - [43, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 4300, 7, 6, 20, 0]
  - [44, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 4400, 6, 6, 20, 0]
  - [45, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 4500, 6, 6, 20, 0]
  - [46, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 4600, 7, 6, 20, 0]
  - [47, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 4700, 5, 6, 20, 0]
  - [48, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 4800, 4, 6, 20, 0]
  - [49, 0.6619373337462808, 0.006619373337462965, 0.06586193312294017, 0, 4900, 9, 6, 20, 0]
  - [50, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 5000, 6, 6, 20, 0]
  - [51, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 5100, 2, 6, 20, 0]
  - [52, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 5200, 3, 6, 20, 0]
  - [53, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 5300, 6, 6, 20, 0]
  - [54, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 5400, 8, 6, 20, 0]
  - [55, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 5500, 10, 6, 20, 0]
  - [56, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 5600, 5, 6, 20, 0]
  - [57, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 5700, 7, 6, 20, 0]
  - [58, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 5800, 10, 6, 20, 0]
  - [59, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 5900, 4, 6, 20, 0]
  - [60, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 6000, 6, 6, 20.01, 0.01]
  - [61, 0.6619373337462808, 0.013238746674925616, 0.09267122672447937, 0, 6100, 10, 6, 20.02, 0.04]
  - [62, 0.6619373337462808, 0.013243748420735755, 0.0926705255496971, 0, 6200, 2, 6, 20, 0]
  - [63, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 6300, 3, 6, 20, 0]
  - [64, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 6400, 2, 6, 20, 0]
  - [65, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 6500, 2, 6, 20, 0]
  - [66, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 6600, 6, 6, 20, 0]
  - [67, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 6700, 7, 6, 20, 0]
  - [68, 0.6619373337462808, 0.006619373337468459, 0.06586193312293949, 0, 6800, 6, 6, 20, 0]
  - [69, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 6900, 8, 6, 20, 0]
  - [70, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 7000, 2, 6, 20, 0]
  - [71, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 7100, 7, 6, 20, 0]
  - [72, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 7200, 7, 6, 20, 0]
  - [73, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 7300, 9, 6, 20, 0]
  - [74, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 7400, 4, 6, 20.01, 0.01]
  - [75, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 7500, 8, 6, 20, 0]
  - [76, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 7600, 5, 6, 20, 0]
  - [77, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 7700, 5, 6, 20, 0]
  - [78, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 7800, 6, 6, 20, 0]
  - [79, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 7900, 8, 6, 20, 0]
  - [80, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 8000, 7, 6, 20, 0]
  - [81, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 8100, 5, 6, 20, 0]
  - [82, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 8200, 7, 6, 20, 0]
  - [83, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 8300, 2, 6, 20, 0]
  - [84, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 8400, 6, 6, 20, 0]
  - [85, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 8500, 1, 6, 20, 0]
  - [86, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 8600, 5, 6, 20, 0]
  - [87, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 8700, 8, 6, 20, 0]
  - [88, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 8800, 8, 6, 20, 0]
  - [89, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 8900, 7, 6, 20, 0]
  - [90, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 9000, 9, 6, 20, 0]
  - [91, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 9100, 4, 6, 20, 0]
  - [92, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 9200, 5, 6, 20, 0]
  - [93, 0.6619373337462808, 0.013272049754496888, 0.09266706146721046, 0, 9300, 8, 6, 20, 0]
  - [94, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 9400, 1, 6, 20, 0]
  - [95, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 9500, 1, 6, 20, 0]
  - [96, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 9600, 8, 6, 20, 0]
  - [97, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 9700, 14, 6, 20, 0]
  - [98, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 9800, 8, 6, 20, 0]
  - [99, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 9900, 11, 6, 20, 0]
# checksum fnv1a64 ae62946693d6f130
