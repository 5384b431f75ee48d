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

rng: 4848378532606491625 8190842026561968203 6364993736604584199 4399993987719800509 4636281107498478439 6560318341085253352 13164989462638050965 6302732770279262485 386874864810449991 17655836986587222883 3076405577492133057 16101802874737626804 16535530785069248708 7409983772718066313 12882142066103567011 2266424623236896959 6655661968977350675 1950057774103955575 17253605627877112914 1648716986278464686 1396583536586043425 11866987986212327790 7891708746049793319 15579264789132609476 9712554220441278665 3917680437132696088 16375005871542762860 17769504566983172897 11200595171617631579 7820993984944376923 16325656511689631278 6868457563318587761 8922862747088651152 16603293095814578764 8583827544090016140 9569205279072346492 3324633170984537264 3845601534526310987 17374827282968411488 16106724341645689567 10076958738153446735 8643773261279320691 17361880622182322302 3212356772242069663 9709272597617509397 8169558270338284068 4539512795498837950 13428028048613780069 11683016360751215346 11565165690831744418 2404947313659672831 5640707813000950111 18163326449220065940 15250085693563367191 15332698414130085424 1840958533182104606 1103057930042551299 15739875335174841378 9542512898718453355 10792675150656304025 3365485161770047168 17425214139201152853 11360664192290466362 10168837079857562530 15501680471821925800 7970670720795608672 7827129995202583134 4529548891553250231 13771791560632594745 7880379021477592554 11906122383621734819 380058085937067396 5879373646622996974 16223879522290016974 6421583247542841174 16862028894632816799 13972127019197688926 3428452548002950147 13075767487458370587 4741530891479317790 5866459594214548019 13029591302844043750 6983557157948377071 9973089724458816960 13162133972671074888 4578248613077347734 6902230288315569701 12382305660551465056 2781717301518698321 8214776221680484903 3984494200262119902 9583553772465343248 2949347992477796120 4072066367333069473 7857614583863533254 18435838732877205465 8569837127842231908 11076236480669567345 972624962904542093 6359039553255539702 1503543073302170314 9166426733655921125 7028059847644269153 1553993818042911552 4114889410976345683 12325460955353975245 10681441287733895521 14366856798731530662 7055012609439508857 18160681930739474287 4976108697459527526 3765088869933215266 6530405094993561215 6200913936360164870 13839160313678336177 12619770467762523616 13165517254953857165 15069314039207559613 12254695834615051798 10943762444249847099 17389653390936892698 839068728466672603 10635185581831825881 12836379098362239569 9880827385512958116 4467836802302339523 11227746712521206596 13099129923933314618 13742226110110770909 14669867044453549058 341925014583088806 11875748991965470837 1703149851474832346 2251471893658886746 12899895064570726464 6718533634490081751 15044959152454314942 3633546312998492491 9504866830734605206 13210224912262032587 16417639674920216169 13373991242052395671 11231204394850378464 3800994855621919547 10130005068812195363 220375174019469733 1127019657438716488 17909965179693201051 12786853642026130707 6458147087189351990 11161840815081875010 13058701818379599609 16360734904574139829 10491462197958880320 6150919032584775123 15263181946034697146 1186804024818181216 1919382533632139806 4175574757736844759 1051407756011861504 10230908136979476610 5709173058014282221 13706740755840689218 2343777575854840188 18022774557902974273 16141926390673706820 14223424967991816338 1296541778051134120 18386667244783095384 11036829365306077125 15447369609482183761 7748040190935835145 12513300625264441992 14630221774647638074 12126324627711912504 3818103650338101684 15894779018144045473 13477114228583169020 10218427130619904093 15979153474823506889 17009402652730987701 16719223801022701248 13730151285714517667 6420126641794450063 17807285657375869473 16564088694766703468 12215627180717431980 14227986785815274554 17882864480596516572 6461307238884345661 14147164238036588812 6934312056636022630 16044435210618893677 2888035159862301446 16571868789782622471 17650397718112209210 14565763520772648817 1248175989713758578 3918813120299041801 3759421777337936196 17370102177193970420 5528942899788166369 10974298973688786360 9112768760755386981 15789347009216905214 12288033043707742131 17494889177675283840 16941059885758125609 15087331983775869553 5773462396044491417 1034871460962644023 5137300172424668138 1635946115345661647 17864767841155144324 2906626144198121385 752765744020441443 10614306492711265005 7552482204708713872 17094963111154809249 18090991577660792473 1062262786742252105 16266872013721632440 9433204013528848725 8209504261309067835 10120095849963956457 6264200448010997328 826171924904922176 1555510070602838087 16366715860785436818 5192879320755085457 11483034527206033584 13543775272951369310 1262233675425003751 10583641020542149776 18348222977207288134 5060858134541777800 3471897585347362210 11640871482282400456 9989312600289635171 12907735312162363654 16040623355968605934 17521175475008589312 12851212082001067405 18112360247340244090 4024806600362954456 17850747238404223215 8772006458857714284 8723347619210463622 1306581785000229028 9720034054952429381 10758455798511062301 7202462050769665876 7897921594427732778 8202236531329381964 13526169789944437268 15525288585737310070 14861063047508117439 15963685431411860027 14718976411338259424 4503265532995324731 1994803856443036864 17776369780808417011 7512184983333660360 2623521196610126011 5537471629422839351 6942619878048720686 6713533370050154707 8439155221520496255 2880198670754987690 3817439641516729670 1180963197143755795 10807726855607641297 17315621058548612605 8978771339934621577 13647441169492684508 6319948618433878686 207568895072408921 14854304159910907137 7935111945040775884 12504109989147065583 6356075289727741921 8791041996491515053 16774587391867260636 8954871378642518556 15144219891425615806 10060563904521040129 15081693099650341887 4931872013002037791 8866970458041163904 3707197558909758312 9785232884465493099 16093453996359226762 13401945007368706870 17561390093858065775 14554899488323648015 2753180229478675108 10689794483145834205 9951553861017543793 7201918284569862398 101125596395577040 11410533704579269065 8509849209870011694 13813394394771469883 8076950990293104927 7492248089816993428 6758618721712338068 13557281889829543586 7020871060664674842 5150745646460280879 2762861189628468253 9808771937040832367 5680531294845040551 82
next_genome_id: 10100
next_species_id: 199
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [1, 13, 28], [1, 14, 30], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [9, 6, 21], [10, 8, 23], [11, 5, 25], [12, 6, 27], [13, 6, 29], [14, 7, 31]]
  splits: [[1, 6, 13], [1, 7, 14], [1, 8, 10], [3, 5, 11], [3, 6, 12], [4, 6, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27310333869664316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05369577536766901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07888402075061776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4394762185049408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7897239382375818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1691347097441962, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9415690552410838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5780711243702459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.830866458929203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.44324589855590085, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3602085024509778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33889673822885613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.21839987380795275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12067498065655302, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16026108597381983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.169146999101387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1270082836583806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12496506838495719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3092330756080073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03455688238669413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5502612412106966, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30829713365280653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07467094009827546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12071003632375188, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.12121859994976086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19437189140795597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15704344972254403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7384683351399715, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.169146999101387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6622322482484716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12496506838495719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37533664756158674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9926477549186443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7172113765733765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27600946244963903, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9839137162806438, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3348233736502227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26060108569941065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.27981858254438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0151191690406004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06413479127584164, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5867106301509188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8251573842698556, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36922070048205463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41943957530791076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.959337671758401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5403233020471094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0941258082471004, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.891635761940383, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43416567287004115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5386249212570571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.014402074481026483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.052062029676518184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12904802719353542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5120479459561486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3185417731610559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2359195709105864, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7586444005684647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0104988074309484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19854627251532103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41820903799005293, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9264836171193345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12071003632375188, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17059654508213828, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22122889899382603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19437189140795597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26694694892106147, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.225048912265376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3678861696722359, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27548513026481114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30906848725327296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8754295910782516, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3018688049395127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6952445144601276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7948755979817743, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9034697599757842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2763887484481184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.152092480799471, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6171261634285443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7759789275758939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17098524424216294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43344615791775754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2162099898889499, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37414055038159055, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.439308266548331, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1650911500110221, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37482721686709014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6622322482484716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09353654961968205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7169212877110162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7897239382375818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.183596340999712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.052852891726789294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5156854190191861, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18874089336996677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6544676040856507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.45494592719312676, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5936930561366633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10576559432759303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.055336005906226185, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7254082906196219, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8427429016350884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6622322482484716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7809782885821412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6288639869937624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7169212877110162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.889984121164776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.497555352660152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.152092480799471, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2434256439460309, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3230784915470602, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5245108958213306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45036936381052695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3427594999845571, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27747103456360955, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5366184769085898, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09896491544527802, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08548995656786756, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8558058013247247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09353654961968205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7430945021277495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4100384272538574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1016406086562711, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4172101583249141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4639254037956682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4590710024142983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6581100252641603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.388494132120409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2658189305988479, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7189846232679427, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1729753531283503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6492853339084549, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7586532875919818, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13310975508480127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.169146999101387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6622322482484716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12496506838495719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.451437388440255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8079555538457783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8009548484254316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6276239576473434, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4463018864132942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3427751088803572, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3182778870426888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39043243339661926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7274631407034191, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3348233736502227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7399163231480004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45643653125697936, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4929564120125414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6129383043492806, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4191367697614735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06413479127584164, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08950047315767673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9569453707793042, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41082373255907195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7809782885821412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8768305924744646, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5002600295219093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9554239194479505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07051300064750121, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38724670516499576, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4043294504859931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12904802719353542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20671049596523575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27747103456360955, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7157848041990316, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3885349439701166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30834031806601925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09353654961968205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24165304835750057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7897239382375818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3521414859457037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6014334856904584, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.848325217006394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4521363688145592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.355622278233613, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10576559432759303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.598492855948911, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13310975508480127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12496506838495719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2583899555577327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8079555538457783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7155573515326652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2842287861040391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39043243339661926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5258719429983849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5458218517103646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9039459493270599, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4947560581771368, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.065462321111159, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13042550801318645, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.923955642075813, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.33963833252188097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.012438178279498446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7809782885821412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6913365078555516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3305043828485063, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.503370197716228, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3240618767256416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9826850366413638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2233092696995207, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.41754982571791677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2297575225810224, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9617292975562762, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4356546590254829, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15437328326572852, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48797934447866087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8741449493644349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4918744095953252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.48475667605767025, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38646455692950266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3735620305912495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.415262518722057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09353654961968205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7430945021277495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4100384272538574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7948520043245315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4639254037956682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6005920973794712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6581100252641603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3520745470456412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3153727741175037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06729945917839517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1729753531283503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.114979701810414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13297691437298664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3735620305912495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6982632320540219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36922070048205463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41943957530791076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27310333869664316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7889128385378044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5855800284644577, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.351745598001025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5698244824413652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39621716421199105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9890835305410509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5721143544828324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1567058178741043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6103216406710519, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1915046984323995, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6811130519137188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18316831684717916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.920106116951221, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6227271385693528, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5348807538938374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1386390449240273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25421584390998453, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5245108958213306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19437189140795597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15704344972254403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3980271225275472, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05574407921149867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7810551452057592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2644081872833968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04695375902179655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.318766012215748, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5780711243702459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5751046129976118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0226867978384124, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22317181956447385, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2949561933626288, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.27981858254438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.093658307360012, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16453593022350554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12067498065655302, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0023770226910078823, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.623148712139301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3781558893004275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2157766150391083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6554366867044361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42471971659976804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.052852891726789294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12677602559228696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5386249212570571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4138898485646444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1382205378076905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10576559432759303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5093099578142118, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2359195709105864, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13310975508480127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3645623449008314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4047902928097833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12496506838495719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41943957530791076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8977267920945442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5855800284644577, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8061844488988664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5115193539100479, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39043243339661926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12784402686667407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1567058178741043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26060108569941065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.27981858254438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13041022366255905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41514825132585, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13310975508480127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07888402075061776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5668514609047828, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4729934779946609, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1691347097441962, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5502612412106966, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5780711243702459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5073081220140996, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7399163231480004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5138034641516472, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.21839987380795275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06413479127584164, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05369577536766901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04818975527045577, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21374178796370324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4394762185049408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5338669170383932, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8143858024325814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.830866458929203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6704571425087819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.21839987380795275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12067498065655302, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.040749540556089536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6227271385693528, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5348807538938374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3159220928571442, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4334165906777315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46989224878852676, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.408498656750947, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3674226757334802, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0791919151573524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19437189140795597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8250695354515326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5025956922521891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.598492855948911, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05369577536766901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3781558893004275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05081472151781233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1347134164396227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7542969232219958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9415690552410838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2550125468426303, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.848325217006394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8127986541425395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1318042485571311, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07090026086610646, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5093099578142118, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12067498065655302, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43913456961736097, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7544740127643428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7809782885821412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7430945021277495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8079555538457783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3640988397876834, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5002600295219093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0687102358931154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39043243339661926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3153727741175037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.27981858254438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5589634064101363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4191367697614735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7157848041990316, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35193659928705534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6485111986939325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2746737419773172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5291505454579852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4665162098307685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7897239382375818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1691347097441962, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9554239194479505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5780711243702459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12625172095214987, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09934155556128749, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03578539263214843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20671049596523575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.49471374481406905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12067498065655302, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05369577536766901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3996188286611475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.21733170851452, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4394762185049408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9955688865955621, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7897239382375818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1691347097441962, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9415690552410838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5780711243702459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.830866458929203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3415091795706373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1318042485571311, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4943410324150064, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.964283839293891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5704155229813818, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2333756753853001, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12067498065655302, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35193659928705534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6500109506959079, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29151178304465397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7430945021277495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6293643409784315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9554239194479505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21978765417324952, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6652039607679432, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4043294504859931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5953568070130356, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.27535431258851, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.012438178279498446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27310333869664316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.019566151651901, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3952716638039842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13082048784077233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2233092696995207, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9332866849364807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20581612496337948, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8741449493644349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4918744095953252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5644063480119853, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8427429016350884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.038366098625438605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6622322482484716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12496506838495719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9894544414973271, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8079555538457783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6290746851554345, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.053417964308755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8850031457760605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3990542027274153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5156854190191861, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8469875415284043, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5245108958213306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5458218517103646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1618038125163321, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.27981858254438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.077293864785012, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4191367697614735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09539757879189976, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9607387126797822, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6500109506959079, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.012438178279498446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7809782885821412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.324864457705748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3305043828485063, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.503370197716228, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.36731560433828, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5746982492202568, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0149959606528651, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07051300064750121, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8903941829381405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.896308820793591, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4976633850045146, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7800542611739139, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4918744095953252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5644063480119853, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6012378855956793, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3791792916656282, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27310333869664316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2440912834473172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.749509959126172, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9167776874318943, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3343142638435572, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9356274090461173, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3678861696722359, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7544740127643428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12496506838495719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7430945021277495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23011558536810225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7144632502999309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3044317425493217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39043243339661926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12205605490318222, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5166966039529297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9887755637907613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5853710674228827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7586532875919818, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0818469557163633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6302391919818308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.415262518722057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5485266906698004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7430945021277495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1016406086562711, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4639254037956682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6597385457759044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2117500226926696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3153727741175037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9657259701431301, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.264615389992752, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15704344972254403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.225048912265376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25803379001158255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37533664756158674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9463788220508291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8519795571002318, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27600946244963903, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3631021403560894, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.473600090493697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6622085237222748, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15715187946419856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43242190659161295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45100297304663184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7809782885821412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7430945021277495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10211649883620624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3307346885220008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6181419447804501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5002600295219093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.152092480799471, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.73387987743601, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18874089336996677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3153727741175037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1339417510121663, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4200651681768686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5589634064101363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27747103456360955, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7157848041990316, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15715187946419856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3735620305912495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.415262518722057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09353654961968205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5490006810308388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4100384272538574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4639254037956682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.152092480799471, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8023879656151387, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5963356434098657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.77093451326203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.173372226386918, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1729753531283503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6156439668306721, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35821429931566656, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3678861696722359, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08548995656786756, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.928565533483546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7430945021277495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8506023858184097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.258711013052868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4590710024142983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.388494132120409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4490531678347569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.036711080531487306, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12133242386599397, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7586532875919818, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07888402075061776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27310333869664316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5135307714882817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1691347097441962, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2966311024080721, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25676505122147386, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.31851533667334314, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5580864824035222, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.48472601214242034, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.047454800612268, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05584925084383585, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1771949515008141, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7897239382375818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.052852891726789294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18881492044687948, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5017178230202085, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30206353817198006, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8503708791221374, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5666528256638885, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10576559432759303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.225048912265376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0703314989595576, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13310975508480127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08548995656786756, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7544740127643428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12496506838495719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.547864017947539, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7144632502999309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4389223639155255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14682681830088934, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39043243339661926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5258719429983849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5458218517103646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04510467406311375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26060108569941065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0152655207567889, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2937134750197831, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4191367697614735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7519030074595267, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3678861696722359, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4446138738625819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.898395738612954, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17187753624802043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7897239382375818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11669886177242779, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27478673976026086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8596568666657812, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4799297533167134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04510467406311375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2530687363617266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5093099578142118, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.016189068023464, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15715187946419856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45100297304663184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5456864004249495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4142088252145828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9763464427625923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0687383383024343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.152092480799471, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.318766012215748, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18874089336996677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4472607159201054, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0791919151573524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33496136576447844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8250695354515326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27747103456360955, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7157848041990316, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8445900766588939, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30834031806601925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43611097955919426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14487701521432145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6009435280536156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7810551452057592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2644081872833968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29183649124238525, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.318766012215748, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2227775303223648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19662593065522938, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5047148403810249, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.473600090493697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.27981858254438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8250695354515326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.598492855948911, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30834031806601925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05574407921149867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4589382929813131, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14168999753655498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5735792758362583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6794100670471561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4223757577468845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4386731355667903, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6173244716755404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.27981858254438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8250695354515326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.598492855948911, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08727237458792914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7014984444544672, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.415262518722057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.048636474714798955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9187275414300691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4100384272538574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1016406086562711, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4639254037956682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1826058052315325, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3520745470456412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3153727741175037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5936930561366633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1729753531283503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5093099578142118, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6503403132208909, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3059353826681881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.337272862996756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7809782885821412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7430945021277495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10211649883620624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.36731560433828, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3540098088260064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2233092696995207, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18874089336996677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12071003632375188, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9617292975562762, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3005500278226535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5589634064101363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24225791302973865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7157848041990316, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13310975508480127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18693301100719523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06338369992525728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5322373968798154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6030894451707745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9958726558080764, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2737665049984344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6859637153374143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.783096175811569, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34345307698374183, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5258719429983849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26659726128533984, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3046941603257326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3419781741114354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2926852402497071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4191367697614735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.31682008353825825, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28724237556250865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3357551842049287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7809782885821412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.503370197716228, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5825041386059338, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2644081872833968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46989224878852676, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.318766012215748, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2227775303223648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12071003632375188, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.44156544030885103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5140122870071293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.27981858254438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8741449493644349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4918744095953252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1671643214436713, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9530263988537975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18264579829585093, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2157766150391083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5436002197821614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3360397946548634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2737665049984344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7313231794551316, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06790076872478829, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5386249212570571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7662394534311403, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12904802719353542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2926852402497071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8956715907649996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3995668582020953, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13310975508480127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27548513026481114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30906848725327296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12496506838495719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6034994296591425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6952445144601276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4729934779946609, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8061844488988664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6111759362178855, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5981052847296328, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6514882307082692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46118175554495067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3348233736502227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.050447518595971574, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15468902930327844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9682295149384428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37414055038159055, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4191367697614735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0891191008949839, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3678861696722359, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16462646045764395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7430945021277495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.595166366907918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6181419447804501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4590710024142983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.360768494775107, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.388494132120409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2658189305988479, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5757421636817495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7586532875919818, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18597703043937064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4505101544362464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5002600295219093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.949899661991294, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3153727741175037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17443463199388892, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27482126233230597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3735620305912495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05574407921149867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41943957530791076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7810551452057592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.351745598001025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8802596072576828, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07065739072628724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5721143544828324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1567058178741043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33496136576447844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.27981858254438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8250695354515326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3735620305912495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6388685849844645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8048327653865138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3436139755219384, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1016406086562711, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6005920973794712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6581100252641603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3153727741175037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6738177083039917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1729753531283503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1010437901566012, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4828955022563166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37533664756158674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9463788220508291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29711948381125586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27600946244963903, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.35378393685521903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.00431445333057201, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1467322714997698, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.473600090493697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7063389933377584, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4540644985370502, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09440055490738736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08102343234533294, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4726824628577355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1397937836490413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.500138663348368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.388494132120409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5813844700525151, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.26461698730438443, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5613458427508983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.628538801990527, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3352357856773738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5558387937494638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3335547764402697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7430945021277495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37533664756158674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5092243596898551, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9463788220508291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7428298421507031, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27600946244963903, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8682073524219001, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2658189305988479, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4304944266213391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49971117597700165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7586532875919818, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.726786336013782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3781558893004275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5493973298926886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23011558536810225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6181419447804501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7068728955539325, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2658189305988479, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5936930561366633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10576559432759303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7586532875919818, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5867106301509188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04973034866609072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1181501256146777, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23011558536810225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6181419447804501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1268053741898905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4590710024142983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.388494132120409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2658189305988479, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1567058178741043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8468570309326315, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6103216406710519, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.009083803420344871, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7586532875919818, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13310975508480127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8251573842698556, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.031199454819950345, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6499814701652757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7559487526560391, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6030894451707745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2591877225482664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7144632502999309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14682681830088934, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1967127924986198, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5258719429983849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5458218517103646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.34205814200696216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5267518082212597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.27981858254438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2926852402497071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3185417731610559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09539757879189976, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2808624527170028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27548513026481114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3005811987768279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.782554331401101, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5548186363440444, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5698750475929675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8701483600564273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.152092480799471, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03603323321018592, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6514882307082692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8991685039689765, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8495985158645605, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15468902930327844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37414055038159055, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.439308266548331, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0891191008949839, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15715187946419856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1954070317551357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03781642098751825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.144056448033773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41943957530791076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7506434150877089, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7889128385378044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6181419447804501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.921499590221384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5115193539100479, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2953077780199249, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15552498252206284, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3153727741175037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17652755780277463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5786609288060336, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6103216406710519, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5589634064101363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35193659928705534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3735620305912495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03781642098751825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36922070048205463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8768305924744646, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4376417532116548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34208710627685335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9554239194479505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07051300064750121, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1567058178741043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.13562763686620377, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.448688263020911, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9607387126797822, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6255452607737384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3781558893004275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09353654961968205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6913365078555516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5755061478267741, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.69716943905987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03595743308913946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0339167318810953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1737461161577123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.848325217006394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23588504335835792, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48797934447866087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8741449493644349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4918744095953252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5644063480119853, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10472513140975753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08548995656786756, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2157766150391083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7430945021277495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6030894451707745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2737665049984344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0966318830802706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9788959887218993, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.814481579394785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5386249212570571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2717347788234807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1126194614597236, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2926852402497071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7586532875919818, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2808624527170028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8251573842698556, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2157766150391083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6578468685369057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6030894451707745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2737665049984344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7103575964156208, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7098190371605577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06790076872478829, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5386249212570571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1018977568123125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3733901477572663, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12904802719353542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14784820454537378, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3185417731610559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3351095076934743, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13310975508480127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16916288390618806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1207068215691973, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6753113504875105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0794024901638692, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7144632502999309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44438870741275094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4590710024142983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.388494132120409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5258719429983849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5458218517103646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04510467406311375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26060108569941065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8411747670157512, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09539757879189976, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15715187946419856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3266365721263981, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13900102889318822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09922347517526464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37938244768412477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.175808899242155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2644081872833968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7495602394381569, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2953077780199249, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18874089336996677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3153727741175037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0791919151573524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5165215300860249, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8987733021288637, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35193659928705534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30834031806601925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05574407921149867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8768305924744646, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1439815122964578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7810551452057592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2644081872833968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.400267216945531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4518418880952212, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8903941829381405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4043294504859931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.44156544030885103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12904802719353542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8724546733497482, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.598492855948911, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04212543380008327, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38827872992411183, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2861458115821676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9443959271235521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2790427025550888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05586418483112998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1016406086562711, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.055926250834403, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3031966208137722, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6005920973794712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3520745470456412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6080523063879072, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1318042485571311, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5280359306270104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4069944832409268, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2515103639302838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.049493990569989474, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4417634416742686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5306872700498545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19487610127289534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14085165598136867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7810551452057592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3000250240833141, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9415690552410838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2227775303223648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.830866458929203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8107719982832942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33889673822885613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.27981858254438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12067498065655302, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12987434497024164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30834031806601925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03451050367284331, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3762067774138313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18824966941724441, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7810551452057592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3397056270025232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46989224878852676, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.318766012215748, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2227775303223648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.24797532592020582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6612558409226774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33496136576447844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.27981858254438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8250695354515326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1069696903768375, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.598492855948911, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35193659928705534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7833472451757572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5291505454579852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8768305924744646, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39377995258226683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0944546371636665, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8061844488988664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14682681830088934, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39043243339661926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4043294504859931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5458218517103646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27982793900264136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26060108569941065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15037907567047615, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20671049596523575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4191367697614735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.448688263020911, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13310975508480127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4958643363306516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12496506838495719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27310333869664316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7144632502999309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14682681830088934, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26916059168341666, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5584011469283272, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20735702800450184, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13266724146245745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0033424587184328, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4191367697614735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3678861696722359, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5768471707096317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30906848725327296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8754295910782516, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7416780547680537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.982542569607932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5939819361165197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.737443149642821, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.183596340999712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.152092480799471, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.30723750840818553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6514882307082692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7759789275758939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17098524424216294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43344615791775754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15468902930327844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06145403055553783, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2021293594017102, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0891191008949839, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6500109506959079, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0400194116167913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09353654961968205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.142291421940666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7897239382375818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.052852891726789294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07051300064750121, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4043294504859931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1068656332905817, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.537897145996086, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34232007009478027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3731455535341577, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5093099578142118, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6503403132208909, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20204805747778593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30834031806601925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05574407921149867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.251386932385641, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7810551452057592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4266402583429758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9539065753077007, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12071003632375188, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9341550545469308, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0791919151573524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19437189140795597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15704344972254403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.225048912265376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3338916501321476, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35193659928705534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6500109506959079, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45100297304663184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1635571697391845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7430945021277495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5385050858662286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5002600295219093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9554239194479505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07051300064750121, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8903941829381405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1171607735658231, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.591903217190252, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24738547446374315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12904802719353542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20671049596523575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5953568070130356, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7157848041990316, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9607387126797822, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.45256729723467604, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.012438178279498446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09353654961968205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6087524947759796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35250988050925175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6730531837418925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9826850366413638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6581100252641603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3401840752827009, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3153727741175037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9617292975562762, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48797934447866087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8741449493644349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.114979701810414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5644063480119853, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3678861696722359, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7039533554603931, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6094015096469572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.498936757113634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27310333869664316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.225988987523792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6851683152380175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0961308080894652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5722510204620289, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42003776593221076, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13310975508480127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7544740127643428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5162585700155542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2555332060230677, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5908349776114578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7144632502999309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2669911172353675, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14682681830088934, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.44920580521917197, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39043243339661926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5258719429983849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5458218517103646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2716106955216078, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8799928086589063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.27981858254438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.912651269230071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13123807719364944, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22682607624532602, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2808624527170028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8251573842698556, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6711859475966726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2157766150391083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6030894451707745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1014730522513272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.722746666513699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7098190371605577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1616277355351694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6817324721458425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1018977568123125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44116905897184017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12904802719353542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2926852402497071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3185417731610559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2359195709105864, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2722722632636805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19327575299493183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09353654961968205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8875014109872197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7897239382375818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.052852891726789294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.848325217006394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5936930561366633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6454307470568151, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.007343792796022, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6503403132208909, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9607387126797822, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.38298468787725454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7809782885821412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6913365078555516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3305043828485063, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.503370197716228, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.36731560433828, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9826850366413638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6182069617738137, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0049233165373646, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12071003632375188, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9617292975562762, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4356546590254829, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6787212783716375, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8741449493644349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4918744095953252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6356311160401192, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35193659928705534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6500109506959079, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41082373255907195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0530963044153685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8768305924744646, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5746982492202568, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7484229687621882, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.071820352092018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8917159089291063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4043294504859931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4909472147618337, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.47361922087311115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12904802719353542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7501047622494772, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20671049596523575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5953568070130356, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5443646476737772, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3678861696722359, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8251573842698556, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2157766150391083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7430945021277495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23011558536810225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2737665049984344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7098190371605577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.388494132120409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2949228282144171, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04510467406311375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12904802719353542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3623461480104506, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2926852402497071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7586532875919818, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05369577536766901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08548995656786756, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7492886511516489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6181419447804501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1691347097441962, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2716440206666073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8385708777963808, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9674585998439397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4605218765065813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1318042485571311, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33889673822885613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6665762478867716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12067498065655302, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32939107351653624, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6500109506959079, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5291505454579852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.910586953084137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09058783681938218, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3401830336653615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5746982492202568, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9415690552410838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5780711243702459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.830866458929203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1318042485571311, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12904802719353542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.35740629723022266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.01852497322950447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6532257197287187, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12067498065655302, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4587179188842425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14652554886217806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09353654961968205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33858251241214954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.106756943405932, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.861140162781511, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9264836171193345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.25709622837410057, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12071003632375188, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09014206031395042, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15704344972254403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.225048912265376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3765584120944516, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19732634067168475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08548995656786756, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7544740127643428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8079555538457783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6181419447804501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8061844488988664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14682681830088934, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39043243339661926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5258719429983849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41046361761426564, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26060108569941065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01660786225839575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09539757879189976, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3678861696722359, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7430945021277495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27310333869664316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7553827610649115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4266759670762297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9932298938095052, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04510467406311375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2729489718784384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7586532875919818, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05369577536766901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07888402075061776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04446634406692507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2182809139613251, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1072966661494714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1691347097441962, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9415690552410838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7543720886875449, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5780711243702459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7759789275758939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16209636767662783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15468902930327844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37414055038159055, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.21839987380795275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.48952123267673486, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9607387126797822, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08548995656786756, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6788680938621706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7809782885821412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7430945021277495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23011558536810225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.503370197716228, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6181419447804501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2233092696995207, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2086564165031618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2658189305988479, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9617292975562762, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04510467406311375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48797934447866087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4918744095953252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1446911856577988, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48663154515347445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09353654961968205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4100384272538574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6023909224692059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9463788220508291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4639254037956682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10240789727498523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.820151356644099, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3520745470456412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3153727741175037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18011190048066256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.473600090493697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3260549767752978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0366240027844804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35193659928705534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6500109506959079, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30906848725327296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5291505454579852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8768305924744646, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2182809139613251, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8320778254959857, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.183596340999712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9554239194479505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.29788693114759335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6514882307082692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7759789275758939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43344615791775754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15468902930327844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20671049596523575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.439308266548331, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0891191008949839, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35193659928705534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6500109506959079, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7511939893650157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6225834263190857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5249246198609605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5746982492202568, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9554239194479505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.20455376374413747, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8903941829381405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6755860466495014, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12904802719353542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10915205561814739, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5257440547714709, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5953568070130356, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.448688263020911, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15715187946419856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6764735212340007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45100297304663184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7809782885821412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7430945021277495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4166450291848558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3440256358579457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3018856010501887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5002600295219093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.152092480799471, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2953077780199249, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18874089336996677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3153727741175037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.047890562386889324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24969904625796996, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7803205330936631, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42011055370671324, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5589634064101363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27747103456360955, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7157848041990316, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8210411775659143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7203935200587008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.955368205104078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09353654961968205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6913365078555516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7041228006463487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.503370197716228, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7897239382375818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.76955429667716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2233092696995207, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.41754982571791677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.848325217006394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4058913997034527, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4356546590254829, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5936930561366633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7183779871763595, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5093099578142118, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0102860928358697, enabled: true}
species:
  - id: 0
    best_fitness: 1.0183331697741278
    last_improved: 18
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10031, 10032, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9914
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3781558893004275, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.09353654961968205, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.13013150658964856, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.5772886810829614, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.7897239382375818, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.5175016909817733, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.052852891726789294, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.848325217006394, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.5936930561366633, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.10576559432759303, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5093099578142118, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6503403132208909, enabled: true}
  - id: 195
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [10030, 10033, 10050]
    representative:
      id: 9951
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5651344369493749, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5216418701490537, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.013763039576368707, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9953811704350385, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6487083653994712, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.28008697092482837, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.54170771898224, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1180119056889408, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.4900749706217362, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6314511410216329, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.46158605011772424, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.21749037489842432, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.27039585915791325, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4290932140909063, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.1290041980772208, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.209997192976829, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0441633438241003, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.2390368531930302, enabled: true}
  - id: 197
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10082]
    representative:
      id: 9939
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3735620305912495, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7210865402388978, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6274465868273946, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2610374378223088, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.4786397072667619, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7144632502999309, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.351745598001025, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2409060852806741, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.426000400324537, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.46286325959574204, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6125407892754401, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5721143544828324, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.026231373999024088, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.21567795444448734, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.023458585595232062, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.1729753531283503, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.3185417731610559, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
  - id: 198
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10010]
    representative:
      id: 10010
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.13310975508480127, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.169146999101387, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6622322482484716, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.12496506838495719, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.451437388440255, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8079555538457783, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8009548484254316, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6276239576473434, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4463018864132942, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.3427751088803572, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.3182778870426888, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.39043243339661926, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7274631407034191, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.3348233736502227, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7399163231480004, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.45643653125697936, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.4929564120125414, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6129383043492806, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4191367697614735, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.06413479127584164, enabled: true}
champion:
  fitness: 1.0183331697741278
  generation: 18
  genome:
    id: 1817
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27310333869664316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
history:
  - [0, 3.551924250010532e-242, 3.5519242500105316e-244, 0, 0, 27, 3, 6, 20, 0]
  - [1, 6.82664697018562e-153, 6.8266469701856206e-155, 6.792427972896672e-154, 0, 125, 4, 6, 20, 0]
  - [2, 2.13909674130899e-28, 2.13909674130899e-30, 2.1283743843581625e-29, 0, 209, 8, 6, 20.01, 0.01]
  - [3, 0.006562428811838166, 6.562429408638535e-05, 0.000652953421868746, 0, 302, 11, 6, 20, 0]
  - [4, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 400, 6, 6, 20, 0]
  - [5, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 500, 3, 6, 20, 0]
  - [6, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 600, 1, 6, 20, 0]
  - [7, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 700, 1, 6, 20, 0]
  - [8, 0.006562428811838166, 6.562430385365207e-05, 0.0006529534208871152, 0, 800, 4, 6, 20, 0]
  - [9, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 900, 4, 6, 20.01, 0.01]
  - [10, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 1000, 5, 6, 20, 0]
  - [11, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 1100, 2, 6, 20, 0]
  - [12, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 1200, 6, 6, 20, 0]
  - [13, 0.006562428811838166, 6.589578208041641e-05, 0.0006529317237702497, 0, 1300, 8, 6, 20, 0]
  - [14, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 1400, 4, 6, 20, 0]
  - [15, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 1500, 7, 6, 20.01, 0.01]
  - [16, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 1600, 8, 6, 20, 0]
  - [17, 0.006562428811838166, 6.562428811838166e-05, 0.0006529534224685477, 0, 1700, 12, 6, 20.01, 0.01]
  - [18, 1.0183331697741278, 0.010314580273978042, 0.10131384500566622, 0, 1817, 3, 6, 20.01, 0.01]
  - [19, 1.0183331697741278, 0.010183360108845968, 0.10132286821639266, 0, 1900, 2, 6, 20.09, 0.09]
  - [20, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 2000, 5, 6, 20.14, 0.23]
  - [21, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 2100, 5, 6, 20.22, 0.31]
  - [22, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 2200, 5, 6, 19.97, 0.09]
  - [23, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 2300, 1, 6, 19.83, 0.01]
  - [24, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 2400, 2, 6, 19.91, 0.01]
  - [25, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 2500, 3, 6, 19.94, 0]
  - [26, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 2600, 5, 6, 19.93, 0]
  - [27, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 2700, 4, 6, 19.93, 0]
  - [28, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 2800, 7, 6, 19.92, 0]
  - [29, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 2900, 5, 6, 19.87, 0]
  - [30, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 3000, 5, 6, 19.88, 0]
  - [31, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 3100, 5, 6, 19.81, 0]
  - [32, 1.0183331697741278, 0.010183331698107461, 0.1013228710713853, 0, 3200, 6, 6, 20, 0]
  - [33, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 3300, 9, 6, 20, 0]
  - [34, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 3400, 13, 6, 20, 0]
  - [35, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 3500, 7, 6, 20, 0]
  - [36, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 3600, 5, 6, 20, 0]
  - [37, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 3700, 6, 6, 20, 0]
  - [38, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 3800, 6, 6, 20, 0]
  - [39, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 3900, 4, 6, 20, 0]
  - [40, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 4000, 7, 6, 20, 0]
  - [41, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 4100, 6, 6, 20, 0]
  - [42, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 4200, 7, 6, 20.01, 0.01]
  - [43, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 4300, 7, 6, 20, 0]
  - [44, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 4400, 10, 6, 20, 0]
  - [45, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 4500, 11, 6, 20, 0]
  - [46, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 4600, 10, 6, 20, 0]
  - [47, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 4700, 5, 6, 20, 0]
  - [48, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 4800, 3, 6, 20, 0]
  - [49, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 4900, 6, 6, 20, 0]
  - [50, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 5000, 7, 6, 20, 0]
  - [51, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 5100, 7, 6, 20, 0]
  - [52, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 5200, 8, 6, 20, 0]
  - [53, 1.0183331697741278, 0.010183540778704394, 0.10132285007934916, 0, 5300, 2, 6, 20, 0]
  - [54, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 5400, 2, 6, 20, 0]
  - [55, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 5500, 5, 6, 20, 0]
  - [56, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 5600, 3, 6, 20, 0]
  - [57, 1.0183331697741278, 0.01018333169851815, 0.10132287107134438, 0, 5700, 8, 6, 20, 0]
  - [58, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 5800, 6, 6, 20.01, 0.01]
  - [59, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 5900, 7, 6, 20, 0]
  - [60, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 6000, 8, 6, 20, 0]
  - [61, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 6100, 7, 6, 20, 0]
  - [62, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 6200, 6, 6, 20, 0]
  - [63, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 6300, 1, 6, 20, 0]
  - [64, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 6400, 5, 6, 20, 0]
  - [65, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 6500, 4, 6, 20, 0]
  - [66, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 6600, 3, 6, 20, 0]
  - [67, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 6700, 5, 6, 20, 0]
  - [68, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 6800, 4, 6, 20, 0]
  - [69, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 6900, 5, 6, 20, 0]
  - [70, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 7000, 10, 6, 20, 0]
  - [71, 1.0183331697741278, 0.010183331697741781, 0.10132287107142157, 0, 7100, 13, 6, 20, 0]
  - [72, 1.0183331697741278, 0.010183332459932581, 0.10132287099481917, 0, 7200, 9, 6, 20, 0]
  - [73, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 7300, 7, 6, 20, 0]
  - [74, 1.0183331697741278, 0.010183331697745393, 0.10132287107142192, 0, 7400, 10, 6, 20, 0]
  - [75, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 7500, 4, 6, 20, 0]
  - [76, 1.0183331697741278, 0.010308949443169122, 0.10131795492308852, 0, 7600, 5, 6, 20, 0]
  - [77, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 7700, 6, 6, 20, 0]
  - [78, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 7800, 6, 6, 20, 0]
  - [79, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 7900, 3, 6, 20, 0]
  - [80, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 8000, 6, 6, 20.01, 0.01]
  - [81, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 8100, 3, 6, 20, 0]
  - [82, 1.0183331697741278, 0.010183331717410373, 0.1013228710694447, 0, 8200, 5, 6, 20, 0]
  - [83, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 8300, 8, 6, 20, 0]
  - [84, 1.0183331697741278, 0.020366663395482557, 0.14256664376837802, 0, 8400, 6, 6, 20, 0]
  - [85, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 8500, 6, 6, 20, 0]
  - [86, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 8600, 3, 6, 20, 0]
  - [87, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 8700, 5, 6, 20, 0]
  - [88, 1.0183331697741278, 0.010245106005906012, 0.10131852671681023, 0, 8800, 6, 6, 20, 0]
  - [89, 1.0183331697741278, 0.010245106005906012, 0.10131852671681023, 0, 8900, 5, 6, 20, 0]
  - [90, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 9000, 10, 6, 20, 0]
  - [91, 1.0183331697741278, 0.010183540778704394, 0.10132285007934916, 0, 9100, 8, 6, 20, 0]
  - [92, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 9200, 7, 6, 20, 0]
  - [93, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 9300, 5, 6, 20, 0]
  - [94, 1.0183331697741278, 0.020366663395482557, 0.1425666437683779, 0, 9400, 6, 6, 20, 0]
  - [95, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 9500, 2, 6, 20, 0]
  - [96, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 9600, 6, 6, 20, 0]
  - [97, 1.0183331697741278, 0.010183761415975023, 0.10132282797331713, 0, 9700, 1, 6, 20, 0]
  - [98, 1.0183331697741278, 0.010183761415975023, 0.10132282797331713, 0, 9800, 2, 6, 20, 0]
  - [99, 1.0183331697741278, 0.010183331697741278, 0.10132287107142166, 0, 9900, 4, 6, 20, 0]
# checksum fnv1a64 6e5b341c3371c103
