taugait_checkpoint: 1
generation: 100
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

rng: 7886302006046320736 7281745452859037268 12077258058932155266 9574872660115276910 10527269183355152769 6987528637142447005 6161072908563773696 13592262179943760405 16906342454033755192 14158954999298124391 7219356985095602348 13540247684717284885 17972108255615787309 125163741688011303 18166890429778710264 3137009749580604201 16394146484793721632 8315352607629582402 17050197899439323229 11493553818467970026 506567934155788370 15983042271135991572 3660001708592166311 2576568527658449889 15983211590584740914 17521265448716164534 12661332591880616565 3240619591565562517 3754946072925731933 16408682952243575206 10251328410373315560 17034634232944248191 10144786789865818794 17143564719882550216 11485186912138336346 3917490134113107089 14921263052205894316 17004213860121923003 10935811531305264142 5949136187351738317 5225820461892979582 3741158951736299837 16774724608877721335 5171045460790191235 14955812137175996909 11219552644751505268 15145897500240988068 14962625386207882728 9692695490697147925 17833869525907281050 17341573640112205778 9838027428807029101 3922816301254888280 992531098863904967 8028183823906416167 16593443811278993854 1445598614683819161 14931972748353677563 1064423415527046554 14344136301594163630 6628120592920298357 6981612062787959312 10819921190553112059 17861611489999332589 16980235412579657171 12952710514367338876 277810318216678883 1174005267519360789 4642296408657119317 10711000599025623449 10716934454443574863 15048631484679235459 6855549549261834571 6290048702820345147 10403063068448285968 10716970625800023894 10527922828756937791 17915282151636515910 12917698448126864574 8592116507653521388 161544986374767310 32375956759217020 16875571849816270798 1035247586737639662 7428730911421341489 6971420370897933597 14260389807600623662 13867197613120090337 5895452309969193816 7545408753708982591 4613310496447072007 4209841691832301449 5285106746767939485 15934265512357555985 2035551859569024536 16783104636640895289 17486305629202297590 1845602082393073301 3482405419881729120 6626095265925302499 2215882637552657225 14359649766645360360 10304701311385482831 8770927526233692689 9261756685128725908 5847776131981083988 657769547365470999 4258805028927704927 2398534809727831314 1616868855828995951 15793635009247761701 12802428307652534725 14834357126769386978 11912666020093725017 7683945344617983654 110672493705897442 13006908498421700504 11053169709322706470 3400289525448365809 12874190133630404168 13285616695740286349 12722272052114241290 16931426632362553029 11819425898526903159 15904840806649535847 3039768362674002105 6236032812404133110 12852879318179099278 12837839281235437675 12880752406710274014 186079853679334888 134024786728007414 9340898149037780704 12043667264129789352 3771849889951123965 14692127962049203652 2135892747917748232 17651485583362121883 11470626953153711833 17527440134905664620 61966928435470633 2326081165192545729 16711346254276477357 8085647139672384052 4057704105487796421 16779921847442987403 10798066251588443394 7914438554952105721 8750501421078113244 9411567586405142040 11622854645235905065 8738254902465085126 12114332130273577324 11074978549896532865 9446631903090809810 4915731600494560638 7295783506395644882 308895669804615055 11172508609942167219 8001768057159705909 10859250801807255764 3296947956628670898 8508694399972776897 15793850937545714238 14146099164083361505 11138570470371326406 8419396177962581021 486699365919072228 1147162588668472263 12042616482191640603 13957889937401040484 11165899049502354553 214468077105478925 18013307768006236893 8286724911688766642 11010426667696256235 4091856958018555823 18119538804528702219 5190150328240946753 12244173410592911454 5306401786810035571 16246698992591478710 933498025842195567 14387959391917533032 2157769103836262790 4053483489018725986 14902896609677217753 8498259959658928410 11524566301995040771 1272778693931165509 11143995224861051487 11965221415197290801 7195725215952834325 14208436304631710772 1385799662147941647 8573947844164201434 16815852439774521328 7472079196453639347 2612790246032374369 18441589289677075569 6700211302696341330 5863631634577183650 17200979778613271975 9512406500600977946 6708144981892494209 18160669545789773270 2018206062199085315 502476416521360133 13179288309427736380 16477032823994086669 526447974757499683 4625081453340746964 3096033871453819035 13491349329852013727 1116240577630191337 12332302981502727390 6751204370265920872 16021255255030071408 7701555271533033443 7945617886420685026 4040957053807793198 14210546351117656658 10093067932880684838 7422375903042383434 6215665284749202895 1781553030145563330 12950039864542825392 13165880659669528866 4592770770056339028 3376420451379507542 13131586598811314005 17117759404643587562 4411290253549827946 12244920937684635757 10928191190507380066 313745000094997319 12063189870691825290 14837749490966083569 15231080771139567909 7504049357534007559 1593803209877796416 9973204881897132642 3679632528726914979 5427101164449854605 3493873180210652057 3995346080203070788 15107398947056472675 17499120259879995730 3958654107156377276 3549343842818824352 16470580587911533582 12957249789099915613 137367097667783472 14499184406341738638 546680614635608752 15384277546521996676 13576291655233891895 15852928385554968805 2490602315202630227 9825909402398490946 9349094918116660346 17433423874133212196 14076536769880749487 5010639515304089621 3609099987055388241 12508782732984365063 11488977865244430952 14439115461740758796 14238917216393727062 17707040120585932092 9337753068537503538 1559803458328850391 16617764857817413402 5739008633420592811 2128397521158364323 14532427948544849488 10708598280841237742 13637365754679976658 378185457507647651 17786983649761110892 14641398691259612470 7728107118882428178 834207685039353119 2295121727090466858 13877281505600589599 15955940958799442992 17584040405936002757 12611618586448030958 14670385772868022986 15623926565571495553 2461870725679551615 13719902681689967727 10755601941257380998 2546161170413336005 11825022380153671299 10533596637245763262 1167703726347584098 2146075554789977511 3664848099509395883 6525994786648704078 11992643022724099498 17595817213391700552 3945332810877244755 15638995114219910679 10500169056160118409 6934477464115467071 5501206443339854465 4038740606316013949 10179383324576411568 11697018447313600368 864572706793400432 3881592775666282830 286
next_genome_id: 10100
next_species_id: 27
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 12, 20], [1, 5, 1], [1, 6, 6], [1, 8, 12], [1, 9, 14], [2, 5, 2], [2, 6, 7], [2, 10, 16], [3, 5, 3], [3, 6, 8], [3, 7, 10], [4, 5, 4], [4, 6, 9], [4, 11, 18], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 5, 19], [12, 6, 21]]
  splits: [[0, 6, 12], [1, 5, 9], [1, 6, 8], [2, 5, 10], [3, 6, 7], [4, 5, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.769751157251415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46655168624487664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.34690970814681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1518956309025271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35866969804352977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6518931556992072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08436101498238452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0407486647644687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.588800507223947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3440349237779249, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02147526387906365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.003570521327907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9955678345991794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.295310841605866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05354243590573016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9009794459213305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10788970037926804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20118365851350217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.282604548199567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7740642345988729, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9165631981094802, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06482439751691538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1072396786260907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.697563442072352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.869851787362237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5588283228551261, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07151111911258079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21663190853058634, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2702260118394868, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5480389472685633, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21417792537412028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10621939282954973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5908223822434464, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.702217911446024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4057690192443353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7526876517649161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4399807798008029, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0804762571084639, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5560724366681518, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3440349237779249, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.769751157251415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5537019688494687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.808450823563392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1518956309025271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35866969804352977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24249604706206962, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08436101498238452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3381377257107957, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8985839746514597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3440349237779249, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12861670101542932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11610189698760431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.569658037953678, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7138406326600812, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6346258990812195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09935002989743325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609389325392828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0804762571084639, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.273373877147498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26768860752450896, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.769751157251415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0921005679660183, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9038885853133607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23713316427184433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.870595817256998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08436101498238452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31151959170446586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4226673254239786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6220926785257259, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.377935083465319, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08403289670182723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5067028731477721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.070563064028021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.597742102774898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7526876517649161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3023009364652718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0439272634571406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2967027452771367, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29549752085921466, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9674244308729998, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18066127825152412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8461976506958515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24439575237781502, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6478217050919344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.310897657401696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33590333262151956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13290339201164253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9997499857467078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.721009437569776, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.377935083465319, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08403289670182723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9955678345991794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9103650143435584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3431998871664286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7526876517649161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1525136874912822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24811336788012586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.844463024995527, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29549752085921466, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21417792537412028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10621939282954973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.34690970814681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8867159496331973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4057690192443353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7526876517649161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1525136874912822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3755523760240498, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.367085641625925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19553534511504844, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3272811460570282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32231140863681523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.34690970814681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25187671126975175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04643135360309414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09935002989743325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33590333262151956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19508391506270117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.588800507223947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.721009437569776, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12217132352067583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06482439751691538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6048492433126431, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24440627705452367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9698695382228827, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6518931556992072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26218976576361197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22481132448634356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.367085641625925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19553534511504844, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.906793383737304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06482439751691538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4335494282365153, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6156765115705631, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.511323941639801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8198034859508212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2723163916768536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5832906170999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.221931255906333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29183507159739724, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7874838512811648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2387781142248082, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23713316427184433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3466003746610947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5567395405530313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0407486647644687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.588800507223947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.022218348807185692, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12861670101542932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11610189698760431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.34690970814681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41867649403497076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8583481946097109, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09935002989743325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9247087851526343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0804762571084639, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.588800507223947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3440349237779249, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7630642410186013, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16845290402683805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.134248634050131, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.295310841605866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0214529853415701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9009794459213305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.981646793743532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1558858593710721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4163339890711306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.054365150571328125, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7991689851629316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08403289670182723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5067028731477721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.070563064028021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6078522618981201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5825015434435934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.418523657770732, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46322518959117276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3423278181782314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29549752085921466, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.245469108098426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16845290402683805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.134248634050131, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8458326764625015, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.063777434279962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6447958412319172, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8143447209348034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31151959170446586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.273373877147498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3841158688468911, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8171399070178224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06482439751691538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7490682088009954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.987641431089473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7662513482252735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8198034859508212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1497915346808658, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21663190853058634, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7366203933792552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5480389472685633, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.377935083465319, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16452253908236192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8039201514685663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.231671639213186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.597742102774898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7526876517649161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5099028123764144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21663190853058634, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3423278181782314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21436650871899432, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21417792537412028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06482439751691538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5849455039331586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9135164353834071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12609643420538547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.310897657401696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1525136874912822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13290339201164253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.588800507223947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13894762521560722, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12861670101542932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.034742078084554096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6442199933058408, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41867649403497076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8583481946097109, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2326824726596997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.031993729892660805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0804762571084639, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.588800507223947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3440349237779249, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.931020024781063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5682513049446625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23713316427184433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09935002989743325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5567395405530313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9234071140612824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7678821305233183, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04805348440527288, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5792307782853978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10621939282954973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9905402117040378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.295310841605866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35866969804352977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6331202814649227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08436101498238452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7803265936237469, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.588800507223947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3127236475999267, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02147526387906365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10621939282954973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9905402117040378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.295310841605866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35866969804352977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9009794459213305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08436101498238452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1558858593710721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.282604548199567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3127236475999267, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5909023897999606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.003570521327907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9955678345991794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9611718205556017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3431998871664286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2989142708181063, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1525136874912822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24811336788012586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2353088006141832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3440349237779249, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6710784077687768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34893708461230627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.34690970814681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9547207991746798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7417812521271454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6518931556992072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08436101498238452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22481132448634356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.367085641625925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19553534511504844, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2946670252876331, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06482439751691538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5849455039331586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2945044983153008, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23713316427184433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2950121802890192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2723163916768536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5832906170999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.221931255906333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.30779475624640806, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5792307782853978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8706583056133441, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9905402117040378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.295310841605866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35866969804352977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6331202814649227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7406381917199543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7803265936237469, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.588800507223947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3127236475999267, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3272811460570282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11610189698760431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8663482484815528, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9698695382228827, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8198034859508212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33590333262151956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5832906170999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.273373877147498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26768860752450896, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3777544729889717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46655168624487664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.08295661703073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26720211240655756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4057690192443353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6518931556992072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33400966582099145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11049205559303733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.367085641625925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19553534511504844, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12217132352067583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46655168624487664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.638320668676106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24440627705452367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35866969804352977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6518931556992072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5567395405530313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4325265401403884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4226673254239786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2813052272246751, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34420539324655997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1455905085668614, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.017167787895062903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07085296029879518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5567395405530313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0407486647644687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.192566937029849, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0960210508635988, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1276197861136232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02423559318753095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6218519899445475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.697563442072352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.597742102774898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2601715949085268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2723163916768536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21663190853058634, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.5781445651727934, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5480389472685633, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2968937986547657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5682513049446625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23713316427184433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09935002989743325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5567395405530313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0407486647644687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5895988261441563, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13692017320421726, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9248739147109326, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11610189698760431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5184883580274667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.063777434279962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6746619780631471, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5567395405530313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2792398899069083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.273373877147498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13692017320421726, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02147526387906365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.003570521327907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.100957361109021, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6156765115705631, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7417812521271454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8198034859508212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10788970037926804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44182297455980146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.221931255906333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.054365150571328125, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4489464020549785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06482439751691538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.366701576686423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23713316427184433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09935002989743325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5567395405530313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34342229880985253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.71220573328328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.30779475624640806, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.421074847890793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8595934589368086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2355806470636501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1901639559819124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.843055242582243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12483199272900841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.621614650488148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1486752140833758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3423278181782314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5386470492200228, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02147526387906365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.003570521327907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9905402117040378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.295310841605866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35866969804352977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6331202814649227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10788970037926804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38327499554153766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.588800507223947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3127236475999267, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8171399070178224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06482439751691538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3863644616663457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1901639559819124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.843055242582243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4903395502092378, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0028291399884160517, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08784312791508972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0856663815878127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18322169055174709, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5846732604085063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06482439751691538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.100957361109021, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4952835742078239, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6277471025239576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8198034859508212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25774852855521935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2281556676922311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.588800507223947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29183507159739724, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02147526387906365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27389637458914773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9955678345991794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.295310841605866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1249169500432353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7380074223606286, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10788970037926804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0804762571084639, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.282604548199567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3440349237779249, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09584646912761008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.003570521327907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.100957361109021, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6156765115705631, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.772559671717829, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7526876517649161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1525136874912822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5832906170999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.221931255906333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29183507159739724, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2968937986547657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46655168624487664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23713316427184433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6518931556992072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3450032737218459, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13729718756534398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.588800507223947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13692017320421726, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21417792537412028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10621939282954973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028688246532415862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9135164353834071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4057690192443353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7526876517649161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1525136874912822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3288156334152772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3423278181782314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8214551318769163, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8113321468442578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06482439751691538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5849455039331586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6500315391224306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3324340651028472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.310897657401696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5160515932065044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13290339201164253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0012252504340347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.30779475624640806, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42086321952465466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13230857510639193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2986901960588348, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9611718205556017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3431998871664286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1072285709500944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1525136874912822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24811336788012586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2353088006141832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3440349237779249, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5792307782853978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5682513049446625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4313579589011423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.295310841605866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23713316427184433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6331202814649227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5567395405530313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9266669242672221, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9307341589765092, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3127236475999267, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26874249639574455, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.003570521327907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3598691729393604, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9611718205556017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3431998871664286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7526876517649161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1525136874912822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24811336788012586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.736251398625927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3440349237779249, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.769751157251415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14976261880961023, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.34690970814681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1518956309025271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2228317730090625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9714298363891862, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14693914911283448, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.801941322899476, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.588800507223947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3440349237779249, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9951161628325769, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.003570521327907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0099311105652105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9611718205556017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4711670039880325, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7526876517649161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1525136874912822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9207878195476408, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.221931255906333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3440349237779249, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2968937986547657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.739042137175088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.070563064028021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.597742102774898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7526876517649161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5567395405530313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6443218515330962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9430472304764312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29549752085921466, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48379238271000796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.41566438815352313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5849455039331586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6500315391224306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3324340651028472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8198034859508212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1121094802874398, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5832906170999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.221931255906333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29183507159739724, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2968937986547657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5400599412055289, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23713316427184433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09935002989743325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5567395405530313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.298239317006155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9430472304764312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13692017320421726, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12217132352067583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46655168624487664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.100957361109021, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24440627705452367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4666252770779198, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8198034859508212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38730704552274375, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22481132448634356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33571458711241253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19553534511504844, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5792307782853978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9386259992507263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9905402117040378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1901639559819124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35866969804352977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6331202814649227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.621614650488148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7224272203798461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3423278181782314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8214551318769163, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4237667163156047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8212697157349415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3661528954786166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14763958096906732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0948105486484216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8530502056265308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.989563739100304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7803265936237469, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.588800507223947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6887057008160512, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.402538050338057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11610189698760431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9897162377264459, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.070563064028021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.597742102774898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09935002989743325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5045081829058558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21663190853058634, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5525457570310675, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3440349237779249, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21417792537412028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11610189698760431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.34690970814681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9135164353834071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2880499081044046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7526876517649161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7729434429629705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6758993088257079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.588800507223947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3440349237779249, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2968937986547657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5682513049446625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11343301492588892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09935002989743325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5567395405530313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5588501662978309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9430472304764312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.129145475988923, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.769751157251415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46655168624487664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3668456430212457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7906961148837894, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7281617791554189, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12011217258136897, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08436101498238452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9643494557456254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.85709203745731, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.30779475624640806, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40836794981772473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9034926873853517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5592318179105755, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17789331469931646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0198353186427227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1582870575249031, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3450032737218459, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.000596550660187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.367085641625925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19553534511504844, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20390688222680708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.026196155162624413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.34690970814681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10597833020993311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374508641550538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8137986838642217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438846543645047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5695427234023622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.367085641625925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3841158688468911, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34731461501868033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2486379281467028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5011086552647096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07411854910818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38477216412609505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.71971369858833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.959330125121361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.737196958827756, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20390688222680708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.026196155162624413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.592730576454123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10597833020993311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0035688259627393026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3470465090569265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438846543645047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2000807661640378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.367085641625925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3841158688468911, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5398242029406647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.026196155162624413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.34690970814681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10597833020993311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374508641550538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8137986838642217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438846543645047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9981847498211658, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.367085641625925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3841158688468911, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20390688222680708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.026196155162624413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3071374133838429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10597833020993311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374508641550538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8137986838642217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438846543645047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5695427234023622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.953791972996539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3841158688468911, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20390688222680708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.026196155162624413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.34690970814681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10597833020993311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374508641550538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8137986838642217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438846543645047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8153055543136172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5558814602782647, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3841158688468911, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20390688222680708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5124993264745901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.34690970814681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10597833020993311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374508641550538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8137986838642217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438846543645047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5695427234023622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.0690178639034693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3841158688468911, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7330618199645376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2486379281467028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1761264691964635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09920317838491438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42213874336411616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38477216412609505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7159780425786446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8430615880341206, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8195085667623808, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20390688222680708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.026196155162624413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.34690970814681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10597833020993311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374508641550538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8137986838642217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.489226157197073, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5695427234023622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.23029381726826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7749248703335112, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6668942653650055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.026196155162624413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2784040362238445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3330507189331027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4765984857082599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8690306918688209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7159780425786446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.367085641625925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8195085667623808, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5339510766393076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2486379281467028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3710865700932015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8137986838642217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438846543645047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5695427234023622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.367085641625925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5384283352400415, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20390688222680708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.026196155162624413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.34690970814681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.020402399571819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2929244072273003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8137986838642217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20137869160315477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5695427234023622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.367085641625925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0333504879919335, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34731461501868033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.026196155162624413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10597833020993311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374508641550538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07411854910818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.792375304681859, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5449385387751429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.959330125121361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8195085667623808, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3860039854077284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.026196155162624413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.34690970814681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39389734394713827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374508641550538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4674318777617652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438846543645047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5695427234023622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.367085641625925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3841158688468911, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6645434413779365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2486379281467028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3710865700932015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1016112268986356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38477216412609505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7159780425786446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.959330125121361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8195085667623808, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20390688222680708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.026196155162624413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.34690970814681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10597833020993311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374508641550538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3921469560339029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438846543645047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7925511551125615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.367085641625925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3841158688468911, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7453953653704581, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2486379281467028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.055839642607127926, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374508641550538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07411854910818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5721611639206038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5695427234023622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.959330125121361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8195085667623808, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.920380729033232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2486379281467028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1199845934016666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3710865700932015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8137986838642217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38477216412609505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2860769152523713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.959330125121361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15522211858854917, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34731461501868033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4258972655562001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6357291806515035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374508641550538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2539863132357563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438846543645047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7159780425786446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.708397824780599, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3841158688468911, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34731461501868033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2486379281467028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7254137383827286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4183043672132678, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07796989942363086, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18327210728676852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38477216412609505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7159780425786446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.959330125121361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13781105889334244, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34731461501868033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.573262262865999, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2136453351931733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07411854910818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38477216412609505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7442373099584337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.959330125121361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8195085667623808, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34731461501868033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2486379281467028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7606267956697619, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3710865700932015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8137986838642217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438846543645047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5695427234023622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.367085641625925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0273788243513358, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34731461501868033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.026196155162624413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.34690970814681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3710865700932015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.029572774046058375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38477216412609505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5695427234023622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.959330125121361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21725549506635644, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34731461501868033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2486379281467028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3710865700932015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07411854910818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7267474773522886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13392564927968664, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.630708274787515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8195085667623808, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23676109854588612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2486379281467028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33163504044442665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07411854910818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38477216412609505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1263312846814568, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.959330125121361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5262144960506059, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7679621318774589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.026196155162624413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3580872037660097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10597833020993311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374508641550538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8137986838642217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438846543645047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5695427234023622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.0863092460153148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3841158688468911, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5692674904173813, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.026196155162624413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10597833020993311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5764601434447899, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0982773576162297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.373508347467689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5695427234023622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.367085641625925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3841158688468911, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34731461501868033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.026196155162624413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.34690970814681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10597833020993311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374508641550538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8137986838642217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6371323008443279, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07472829090967636, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.959330125121361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8195085667623808, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34731461501868033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.025380672401842788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.34690970814681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10597833020993311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3710865700932015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6578593798035804, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38477216412609505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5695427234023622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.959330125121361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8195085667623808, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20390688222680708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2486379281467028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.34690970814681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2349254235568956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8137986838642217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38477216412609505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3266989482815196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.367085641625925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3326178518373837, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25060713470344176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5423437528772763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.016225697233368863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07411854910818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38477216412609505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7159780425786446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.959330125121361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0969756378744915, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20390688222680708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4490278654907112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3138295916902516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374508641550538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07411854910818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438846543645047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5695427234023622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.6370782410148093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3841158688468911, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20390688222680708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2486379281467028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.96792622752336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9742743749768562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8683933104288057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8137986838642217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.438846543645047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7159780425786446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.834087878370919, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8195085667623808, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34731461501868033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5202849409181673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7955670663922776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3710865700932015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07411854910818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7395155849049453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7159780425786446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.959330125121361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8195085667623808, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20390688222680708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8790026980712509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.34690970814681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10597833020993311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374508641550538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8137986838642217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38477216412609505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7159780425786446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.568626717266742, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1149819415389484, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4244990839660028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2486379281467028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9195426424429147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47725691215744215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1581997843189566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07411854910818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38477216412609505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5695427234023622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2966817661698777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3841158688468911, enabled: true}
species:
  - id: 0
    best_fitness: 1.6898265817498626
    last_improved: 2
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9963
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7874838512811648, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.1699790946709525, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.275848643976616, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.48846885959597686, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.22298520472235386, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9059873096308662, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.3052507504687571, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.0407486647644687, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.4568664352946856, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6551987311717301, enabled: true}
  - id: 26
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10039]
    representative:
      id: 10039
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.421074847890793, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8595934589368086, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2355806470636501, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1901639559819124, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -4.843055242582243, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.12483199272900841, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.621614650488148, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.1486752140833758, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.3423278181782314, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5386470492200228, enabled: true}
champion:
  fitness: 1.6898265817498626
  generation: 2
  genome:
    id: 269
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16318723488773623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4890203574304018, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1739039865829755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12928362887349154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9131196888976756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5921417934155213, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3579106959573972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8274802201051451, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4087334622034897, enabled: true}
history:
  - [0, 0.5206606938723509, 0.024023318847325618, 0.1049365939804053, 0, 79, 1, 6, 10, 0]
  - [1, 0.7139907065251485, 0.081414490035721, 0.18865773815567047, 0, 107, 1, 6, 10, 0]
  - [2, 1.6898265817498626, 0.15525356009677607, 0.29520925846807716, 0, 269, 1, 6, 10.01, 0.01]
  - [3, 1.6898265817498626, 0.3049213111954397, 0.4159527199711171, 0, 300, 1, 6, 10.06, 0.07]
  - [4, 1.6898265817498626, 0.3411225775802075, 0.38235265077014613, 0, 400, 1, 6, 10.05, 0.13]
  - [5, 1.6898265817498626, 0.4205991232674019, 0.481137411666823, 0, 500, 1, 6, 9.97, 0.14]
  - [6, 1.6898265817498626, 0.4139501511664042, 0.43254870378577376, 0, 600, 1, 6, 10.04, 0.14]
  - [7, 1.6898265817498626, 0.32580928164670825, 0.46386147900065183, 0, 700, 1, 6, 9.98, 0.15]
  - [8, 1.6898265817498626, 0.4994985360131329, 0.5106200216850434, 0, 800, 1, 6, 9.9, 0.09]
  - [9, 1.6898265817498626, 0.41065964689997536, 0.41831158661412193, 0, 900, 1, 6, 9.97, 0.09]
  - [10, 1.6898265817498626, 0.5939863477852712, 0.5442532818184325, 0, 1000, 2, 6, 10.05, 0.04]
  - [11, 1.6898265817498626, 0.6861500858276749, 0.5566476315736503, 0, 1100, 1, 6, 10, 0]
  - [12, 1.6898265817498626, 0.6342959251958458, 0.5619713521020585, 0, 1200, 1, 6, 10, 0]
  - [13, 1.6898265817498626, 0.6789196839046192, 0.5800832910546242, 0, 1300, 1, 6, 10, 0]
  - [14, 1.6898265817498626, 0.6481101785706761, 0.5108349462750031, 0, 1400, 2, 6, 10.01, 0.01]
  - [15, 1.6898265817498626, 0.7436831891456873, 0.5644351174823907, 0, 1500, 2, 6, 10, 0]
  - [16, 1.6898265817498626, 0.8167849556070277, 0.5808861530492366, 0, 1600, 2, 6, 10, 0]
  - [17, 1.6898265817498626, 0.7413963206895465, 0.6025520631231426, 0, 1700, 1, 6, 10, 0]
  - [18, 1.6898265817498626, 0.783647952047449, 0.5743565579120862, 0, 1800, 1, 6, 10, 0]
  - [19, 1.6898265817498626, 0.7799302167973707, 0.5638217918043119, 0, 1900, 1, 6, 10, 0]
  - [20, 1.6898265817498626, 0.7259498597737448, 0.5842926916546377, 0, 2000, 2, 6, 10, 0]
  - [21, 1.6898265817498626, 0.854042818086297, 0.6665754784300858, 0, 2100, 1, 6, 10, 0]
  - [22, 1.6898265817498626, 0.8361273238490824, 0.63065812087263, 0, 2200, 2, 6, 10, 0]
  - [23, 1.6898265817498626, 0.8406472111727064, 0.6323373072747317, 0, 2300, 1, 6, 10, 0]
  - [24, 1.6898265817498626, 0.8284406083577244, 0.6278896141751924, 0, 2400, 1, 6, 10.01, 0.01]
  - [25, 1.6898265817498626, 0.754034120541379, 0.5930104811072012, 0, 2500, 1, 6, 10, 0]
  - [26, 1.6898265817498626, 0.6806221288806714, 0.5888790521208489, 0, 2600, 1, 6, 10, 0]
  - [27, 1.6898265817498626, 0.8003137187833644, 0.6181542527627223, 0, 2700, 2, 6, 10, 0]
  - [28, 1.6898265817498626, 0.6427919708475186, 0.5650158318668527, 0, 2800, 3, 6, 10, 0]
  - [29, 1.6898265817498626, 0.7727548381206439, 0.6252990481875743, 0, 2900, 3, 6, 10, 0]
  - [30, 1.6898265817498626, 0.5740754979190191, 0.48232028273660543, 0, 3000, 3, 6, 10.01, 0.01]
  - [31, 1.6898265817498626, 0.6475880823644876, 0.5756121161223173, 0, 3100, 2, 6, 10, 0]
  - [32, 1.6898265817498626, 0.7127562972257325, 0.606542998387005, 0, 3200, 2, 6, 10, 0]
  - [33, 1.6898265817498626, 0.7609633494249998, 0.6074864454199419, 0, 3300, 3, 6, 10, 0]
  - [34, 1.6898265817498626, 0.7685074267889905, 0.6115358993690326, 0, 3400, 3, 6, 10, 0]
  - [35, 1.6898265817498626, 0.7758249130717132, 0.5856731196710478, 0, 3500, 3, 6, 10, 0]
  - [36, 1.6898265817498626, 0.7100231391182329, 0.5541657153913372, 0, 3600, 3, 6, 10, 0]
  - [37, 1.6898265817498626, 0.6779508223492873, 0.566420845531805, 0, 3700, 2, 6, 10, 0]
  - [38, 1.6898265817498626, 0.7164210254113362, 0.602071970768077, 0, 3800, 3, 6, 10, 0]
  - [39, 1.6898265817498626, 0.77069611548784, 0.6300367030036241, 0, 3900, 4, 6, 10, 0]
  - [40, 1.6898265817498626, 0.7990447415329691, 0.6754689238493996, 0, 4000, 3, 6, 10, 0]
  - [41, 1.6898265817498626, 0.6188313207344452, 0.6001999205010405, 0, 4100, 3, 6, 10, 0]
  - [42, 1.6898265817498626, 0.7456015175174656, 0.5766780689753761, 0, 4200, 3, 6, 10, 0]
  - [43, 1.6898265817498626, 0.8047956020199823, 0.6106764248654342, 0, 4300, 2, 6, 10, 0]
  - [44, 1.6898265817498626, 0.9022724862957575, 0.6233169773548284, 0, 4400, 3, 6, 10, 0]
  - [45, 1.6898265817498626, 0.7254620935270608, 0.6046085693136297, 0, 4500, 2, 6, 10, 0]
  - [46, 1.6898265817498626, 0.8005498701087813, 0.6105952427351174, 0, 4600, 3, 6, 10, 0]
  - [47, 1.6898265817498626, 0.6822917776041622, 0.5812850411175453, 0, 4700, 2, 6, 10, 0]
  - [48, 1.6898265817498626, 0.7298619875616299, 0.5928025697041028, 0, 4800, 2, 6, 10, 0]
  - [49, 1.6898265817498626, 0.662182107435514, 0.589176247547454, 0, 4900, 2, 6, 10, 0]
  - [50, 1.6898265817498626, 0.7384426844215488, 0.6157722347598683, 0, 5000, 1, 6, 10, 0]
  - [51, 1.6898265817498626, 0.7435305077223322, 0.6035000477990682, 0, 5100, 1, 6, 10, 0]
  - [52, 1.6898265817498626, 0.8830399407567394, 0.6245594258315252, 0, 5200, 1, 6, 10, 0]
  - [53, 1.6898265817498626, 0.8203270268477312, 0.6521725810020098, 0, 5300, 1, 6, 10, 0]
  - [54, 1.6898265817498626, 0.8070013718919111, 0.6010642063541364, 0, 5400, 1, 6, 10, 0]
  - [55, 1.6898265817498626, 0.7124981342191826, 0.5768366652098239, 0, 5500, 1, 6, 10, 0]
  - [56, 1.6898265817498626, 0.7836368767772118, 0.6014675406333242, 0, 5600, 1, 6, 10, 0]
  - [57, 1.6898265817498626, 0.9541761037949226, 0.6608401984466072, 0, 5700, 2, 6, 10, 0]
  - [58, 1.6898265817498626, 0.8427532684765849, 0.6152047467644651, 0, 5800, 2, 6, 10, 0]
  - [59, 1.6898265817498626, 0.8452883055381253, 0.6300364875408914, 0, 5900, 1, 6, 10.01, 0.01]
  - [60, 1.6898265817498626, 0.874924172590255, 0.6945599615901092, 0, 6000, 2, 6, 10.01, 0.01]
  - [61, 1.6898265817498626, 0.7794759365761706, 0.6713482756388917, 0, 6100, 1, 6, 10, 0]
  - [62, 1.6898265817498626, 0.8148962142626144, 0.6255620567947489, 0, 6200, 2, 6, 10, 0]
  - [63, 1.6898265817498626, 0.7709021486510794, 0.6053852138995566, 0, 6300, 2, 6, 10, 0]
  - [64, 1.6898265817498626, 0.7593662504695758, 0.6274916669003406, 0, 6400, 2, 6, 10, 0]
  - [65, 1.6898265817498626, 0.6882613132410041, 0.6363392515427948, 0, 6500, 2, 6, 10, 0]
  - [66, 1.6898265817498626, 0.8665766631179233, 0.6550525981421016, 0, 6600, 2, 6, 10, 0]
  - [67, 1.6898265817498626, 0.8506721884644497, 0.6812866764290356, 0, 6700, 2, 6, 10, 0]
  - [68, 1.6898265817498626, 0.7784656152294496, 0.6427272295366718, 0, 6800, 2, 6, 10, 0]
  - [69, 1.6898265817498626, 0.8277001832392376, 0.6101729199375189, 0, 6900, 2, 6, 10, 0]
  - [70, 1.6898265817498626, 0.6409287214664239, 0.5949946515370206, 0, 7000, 1, 6, 10, 0]
  - [71, 1.6898265817498626, 0.9357766101833684, 0.6493356789564, 0, 7100, 2, 6, 10, 0]
  - [72, 1.6898265817498626, 1.0078870650948504, 0.6637893036602457, 0, 7200, 1, 6, 10.01, 0.01]
  - [73, 1.6898265817498626, 0.9136062750965931, 0.661187020786751, 0, 7300, 1, 6, 10, 0]
  - [74, 1.6898265817498626, 0.9438166418919098, 0.6899102126624376, 0, 7400, 1, 6, 10, 0]
  - [75, 1.6898265817498626, 0.8396222295628968, 0.6604000804537509, 0, 7500, 1, 6, 10, 0]
  - [76, 1.6898265817498626, 0.8578518720201836, 0.7218683179659142, 0, 7600, 1, 6, 10, 0]
  - [77, 1.6898265817498626, 1.0821096340807663, 0.6598574331440484, 0, 7700, 1, 6, 10.01, 0.01]
  - [78, 1.6898265817498626, 0.9991200138371994, 0.6452272605130539, 0, 7800, 1, 6, 10, 0]
  - [79, 1.6898265817498626, 0.9448910476799669, 0.6652495435728344, 0, 7900, 1, 6, 10.01, 0.01]
  - [80, 1.6898265817498626, 1.0425575551305828, 0.650372770407093, 0, 8000, 1, 6, 10, 0]
  - [81, 1.6898265817498626, 0.9060338403652036, 0.696046948092591, 0, 8100, 1, 6, 10, 0]
  - [82, 1.6898265817498626, 0.7770921135397164, 0.6438673756060027, 0, 8200, 1, 6, 10, 0]
  - [83, 1.6898265817498626, 0.9627226758376772, 0.6935812874270402, 0, 8300, 1, 6, 10, 0]
  - [84, 1.6898265817498626, 0.9639815970606569, 0.6635348641198251, 0, 8400, 1, 6, 10, 0]
  - [85, 1.6898265817498626, 1.0102033492466833, 0.6909478576053579, 0, 8500, 2, 6, 10, 0]
  - [86, 1.6898265817498626, 0.778437319379252, 0.6878285844273287, 0, 8600, 2, 6, 10, 0]
  - [87, 1.6898265817498626, 0.8106598543903063, 0.6877113374424388, 0, 8700, 2, 6, 10, 0]
  - [88, 1.6898265817498626, 0.8584004036273256, 0.6520817927731923, 0, 8800, 2, 6, 10, 0]
  - [89, 1.6898265817498626, 0.8660709215419499, 0.653930174402268, 0, 8900, 1, 6, 10, 0]
  - [90, 1.6898265817498626, 0.8906467686069081, 0.6334647627461385, 0, 9000, 1, 6, 10, 0]
  - [91, 1.6898265817498626, 0.9597238730513155, 0.6544545657642256, 0, 9100, 1, 6, 10, 0]
  - [92, 1.6898265817498626, 0.9594521893664214, 0.6971086168455376, 0, 9200, 2, 6, 10, 0]
  - [93, 1.6898265817498626, 0.784416077273081, 0.7018031404013373, 0, 9300, 1, 6, 10, 0]
  - [94, 1.6898265817498626, 0.7764545079101863, 0.6820092668915637, 0, 9400, 2, 6, 10, 0]
  - [95, 1.6898265817498626, 0.8910727076981968, 0.6581102967017602, 0, 9500, 2, 6, 10, 0]
  - [96, 1.6898265817498626, 0.9159032253323172, 0.6592376994174551, 0, 9600, 2, 6, 10, 0]
  - [97, 1.6898265817498626, 0.8923678810361417, 0.7493883854681052, 0, 9700, 1, 6, 10, 0]
  - [98, 1.6898265817498626, 0.8727472553164651, 0.6798901994071499, 0, 9800, 2, 6, 10, 0]
  - [99, 1.6898265817498626, 0.9162388983379531, 0.6585321779276383, 0, 9900, 2, 6, 10, 0]
# checksum 8445dbafbebd3a48
