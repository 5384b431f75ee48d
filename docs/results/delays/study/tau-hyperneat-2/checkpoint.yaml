taugait_checkpoint: 1
generation: 46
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

rng: 17506964856126326923 12874991883538667056 5028614411599735438 3569381034810127104 8408409237431396720 7402655103790937582 14434985932705421772 8107320814174624970 18022108668202067826 649692589276091397 7585610248080622530 13949409340997956814 1106816285810074960 11153667274105508975 1444080631347823703 10877217813556242431 17936297108993447091 11589123502573199150 7886372507442528820 3527125793916998140 15878901948739776673 16718708113588908666 6674876746468602736 8871972273183580555 14004284672910168797 3302751047330112927 13090234548143726096 17659655833241948929 16208304437477671989 17351334146909516598 2262745348989627963 10639667549732901233 12738456838926349190 17341517449765374919 3573676247197056840 15950159490045147751 6744137950909039481 4622001508543174774 90942585935012919 3663150489517130512 17573075321376422146 7516188309599575795 11607326620293938462 12504987211422479552 4386958547461082825 7649337122820046082 7596575628799747711 15893499036499296763 16948295414032175306 1988198559284121943 18210574955195317654 15196432179931522479 5063365895375779672 2010257823416435803 15320295177616790652 13331926968029560214 12124306544963916755 15446767364580275293 11209923818161788641 13531318011974155899 1047466405638121607 13361830784783934492 1798257986365301991 15675465926416489240 9030102585930223930 6085088540281557710 17326021268432907016 2411306564000140044 77978014227471382 3018658605018837539 4035925304731605405 17906554112374412032 4659014612413305493 4533738086984454077 12127329127577332989 11997174361799334357 8548804118850084836 17329184692378357183 514211599090705697 10678302312811217691 6256570800007630962 16340707576484541087 728938015630998661 12435964167823600335 16356846339222359049 2563216576439563068 8801022406893839397 3884071477596991034 4536141292428538524 16351343457742182348 10977720054143519242 7311332414466633866 1685015204879971514 1222479577780185044 17304078506906623319 4314840703124419635 17931606313441752523 5492705008533469803 8927293680274577961 4665365784517407613 7884230766589464347 15632787319597243646 14006373736906791408 14746359676524378485 18187952958213973489 15016245852933192956 4798310682593206397 16828504229332955547 8572726067992756185 13118123177065371300 10249036416820425401 12523734173409989744 12462013602832220419 9908119072501732064 9348042099171964155 3641129407817699045 9369848067677187618 552642898383198191 11369033408705265130 7625058189762585150 16764665692095076072 6287832381799849581 15891159727432169571 2038152982950097370 2556749515904424568 14639133019179036479 6093106866211974281 13306287192108436805 14542284076505603874 7328365168277965857 11639260780030869755 11982331448350546994 15646398527972536763 17545151101653383240 951200806473076786 8975205145162186695 12863475325938243438 17192510359124589838 10473258335322574852 15548628718691620444 10053923280814455957 11228676918722510996 17184475189014392212 12414100425555311161 2155977900708340900 2641798140188512179 6057023552876818529 1692930315528826992 18303485650854006687 3900788996468652107 3928921200860119406 4569371344713296603 16469164891440605668 12299578641380941075 6811137415297420080 14728286056050083314 9728749886982679132 5917688852071938123 17148726090562780457 12712529120708396397 185937371884313017 2604923549459691279 8440175427003551523 13508611870525608025 15288903266156906146 3571120075525037840 16739225280241814936 16794034327088796790 17194960695823821894 12219238968640489489 2404652972810903933 12796801860578465852 2220315252358567956 12231711765761265126 8109371657516971533 10545687756907756482 8319299094571118824 8223292497021969115 8854237416581951391 2169004991089464033 9839036310259458886 4599597113279884181 6195023046459815803 1467841861186012302 9505201438614952565 18273577873251149105 17434530665514135799 13721163916043109146 6874273732214320490 3097576970228406094 11196737562060051431 2039324261316494628 14517030349572266168 939446259210393676 13017990883671016770 10991720019535105667 16655814473780995891 14972639189875660991 16871956198444642955 2814234762902539525 1034298938269822089 18383781434225804443 5201582960504690119 5512300443389848926 4804396758438233114 11985086956205268820 18295227333909362240 9290671237254670505 12275088378771528532 7095106011749944797 12983486697987151123 2957676961741181508 15291313127598125706 11999541852757021726 4800685796134472770 8248479539397246669 3832723333518008708 7993686300717857784 15620384556817434926 13287366339326617995 16336791790646541250 2079352001412326607 8081459590849092197 15755918779887595042 9068188568958331053 6798886421244973913 5023451706492971617 10191452392498471935 3112569924653867481 4333655540761360202 14671732932582465698 10572581119080947249 7751721039927307053 450988031629899576 11375993499267341465 11348411917078186106 10136217208964169885 14709838907319225472 16724645305034564805 14714436902316513036 7338762366247985370 10824426192957496430 10529693614255249377 657689943732924806 7916322886973797697 1006536645023390635 2767916664071111439 7438637746277378935 7098712179128474327 9891832080746490356 12758882824657608713 15697487768300526393 6230413956527206114 1228251826051431672 17276025540460762838 14205336375888208611 16128085211500801383 12969342696757212456 7142502248683409253 60955380499857626 5472014745209780323 27656467685870447 12950710034874293013 17960569153636562102 4684620981514104774 7126477126919770563 16242825271386418698 8204900644495530770 13602525322944560044 13632525120231955987 17749649643167265606 6905927380026998387 3171658021895263986 13978612008453367723 13204261105143169923 1694839416132810928 2185139657257628107 14997701991878052377 11080955797683354013 14107748763838764656 16419514657316769390 15296743441635102938 12984157171994540648 8595371631460632962 14893538474986756083 9569132902112750651 957357387811582134 14746319484742345146 5830620198531939590 6987550480290930115 14696536673523513757 8073407606790284939 15557918519416213689 10598439238939911754 14718661950289535927 3339876351223326282 17830652003362396154 9035185740838897485 7535625434403503425 12134773761472182377 3876386148274085282 11875099018017961374 15750565537999036084 16508526011511257126 8192827170637342842 11156634439903369465 2010895325783787059 7078152653673552023 16498957461107548035 5158842462274432914 14912637961884203837 1620937754701887582 161
next_genome_id: 4700
next_species_id: 76
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 12, 26], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [9, 8, 21], [10, 7, 23], [11, 6, 25], [12, 7, 27]]
  splits: [[1, 7, 12], [2, 7, 10], [3, 8, 9], [4, 6, 11]]
genomes:
  - id: 4600
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3501765543416424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6527580293487618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5932731543439327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28655507525372803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19528416539249238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6990806858415197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.050512498575408626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44740583433920317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8418545659053607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5920284260532701, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7018868561449665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0026652226198923823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0275506151852285, enabled: true}
  - id: 4601
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14192223538918908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08053263531550692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6855676378882347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28655507525372803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8985271788174543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19528416539249238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6990806858415197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.050512498575408626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7054197955862753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.192664949104774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23859125561071848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5920284260532701, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7018868561449665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35975833642376415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.364440543168728, enabled: true}
  - id: 4602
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3501765543416424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6760850907506522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9795718491968224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31858506293229605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.085262019025436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2287513160968409, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28655507525372803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19528416539249238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6316042417327359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.050512498575408626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3347956053335704, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5322920054661116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5594270607939889, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8678789764615115, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2623020430925258, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0026652226198923823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0275506151852285, enabled: true}
  - id: 4603
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3501765543416424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08053263531550692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1772541689476337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5932731543439327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28655507525372803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8040966742786256, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2429152267577168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19528416539249238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6316042417327359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.050512498575408626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3521196405883777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5086254108879689, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.281296317746171, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2623020430925258, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4581373109551324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0275506151852285, enabled: true}
  - id: 4604
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5325688334250636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4846583740858893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4637884451746239, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5932731543439327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12866066864522144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4116882602105968, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.072013928475859, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.589386369060874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.050512498575408626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44740583433920317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5411750710036826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.060142176519296986, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7018868561449665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0026652226198923823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0275506151852285, enabled: true}
  - id: 4605
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3501765543416424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2029394755633045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5932731543439327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28655507525372803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2429152267577168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19528416539249238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6316042417327359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.050512498575408626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2557774795907652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5086254108879689, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.281296317746171, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2623020430925258, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0026652226198923823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0275506151852285, enabled: true}
  - id: 4606
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3501765543416424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8503148694426834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6527580293487618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24501655592941773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2355924213875527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28655507525372803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4311874192104153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.41301938851694353, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5899700888603636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.050512498575408626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44740583433920317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8418545659053607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5920284260532701, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7018868561449665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0026652226198923823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0012149347468861649, enabled: true}
  - id: 4607
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3501765543416424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.45320099319725515, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6527580293487618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9477709741723461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5934242858994165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5192417924984276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20038454372128994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6739067205889884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19528416539249238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6990806858415197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.050512498575408626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44740583433920317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9011185576996079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5920284260532701, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6459960166285336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0026652226198923823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0275506151852285, enabled: true}
  - id: 4608
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2785990496224192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4846583740858893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4637884451746239, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9477709741723461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1433208650523656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7460762551333534, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7269564434124967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7623636365475746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17624107060252547, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43896821341499764, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.050512498575408626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7459674784236856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7116615874179524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8418545659053607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9063770266150473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7018868561449665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25920952731927516, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15050061973850798, enabled: true}
  - id: 4609
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3501765543416424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5753069175667591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08053263531550692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5932731543439327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13491357615546076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8937700603160605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8040966742786256, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19528416539249238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6316042417327359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.050512498575408626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.22054538373132584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7116615874179524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5086254108879689, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.281296317746171, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5237270605314998, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.016322253319200244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15050061973850798, enabled: true}
  - id: 4610
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3430734351524445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.684611259840252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1576066232283826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8975075355680895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5511698504635029, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.035637540198311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5079700323936542, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9225769922431966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505024916800912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8863239834545706, enabled: true}
  - id: 4611
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3717202784085858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0980387628355945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0013417612543695223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9195036360407776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5836837718660102, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6033097169463455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0761843706341225, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1088257153234604, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28297880129266306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5161579738827033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.653390914542094, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43216865676668836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5538316897901105, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0563267024063852, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.505276082374755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.607347010969968, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07054556076348917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6202488383903217, enabled: true}
  - id: 4612
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.713535394681444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.089978895354551, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6280002205149279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.884213566723382, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4677647715283852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8130064835553092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7067609700853896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1576066232283826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.5048352470280233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4512229075131028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.586327923045416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9534896063322328, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4511828569920685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.333289837492213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7073120274466358, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6559547848256225, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7807388877787458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.308191514785254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6749203343568037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.503359195390073, enabled: true}
  - id: 4613
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4038053063180707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.089978895354551, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08812505883454147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.217330724946862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.301290886932069, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1576066232283826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.202298360227398, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1427659684819105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.733151582439147, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9042999537780811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43216865676668836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8144597053681838, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3986394681404422, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5814252804815342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8890983467598743, enabled: true}
  - id: 4614
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3714644685216766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3714394914628336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.258260215710858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4576463781373747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.684611259840252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.021668922179589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8975075355680895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5511698504635029, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9984755954563123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0400089771932621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8139644250550103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4848835165429775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0563267024063852, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505024916800912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3661780911887083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4675644568695525, enabled: true}
  - id: 4615
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7299098492677338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.028967542150611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2784711359920913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.812921575178394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3658229116169769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25685105271488695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23693592234660343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.139484635868144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.697104000805944, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.710246190643268, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07720778653194993, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2816118177241196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16197711791339464, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8973941390385878, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01837798609572172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7807388877787458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.875963420818346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07054556076348917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5083871697412383, enabled: true}
  - id: 4616
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.713535394681444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1506365300912327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6280002205149279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.884213566723382, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.175784041265525, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5402428994177364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47387610877859243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0761843706341225, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31076164758494773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4512229075131028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12137921219043912, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0400089771932621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6066257216683364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.420238101831065, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5365380608252772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8943249196542642, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7807388877787458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.44562334201977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07054556076348917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.503359195390073, enabled: true}
  - id: 4617
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1361255041621425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8236939868887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9186383681160579, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1393606450813552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.49207168156744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1576066232283826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4358233665332232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5511698504635029, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.888202735298071, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07720778653194993, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8632999922645965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.52026260884022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8973941390385878, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.39103027402426516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8863239834545706, enabled: true}
  - id: 4618
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.713535394681444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1506365300912327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7457093873867372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7908317730685537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8130064835553092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.119193542788488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1576066232283826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.958701333764832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4252996257507138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.212040791748327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.47214532215094057, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.26453160192032465, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6832019267439992, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505024916800912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4865019434008822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.298174711097168, enabled: true}
  - id: 4619
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1361255041621425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1462504907437783, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4983217632440286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.812921575178394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.684611259840252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3696627492901833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.070381707684554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.697104000805944, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.710246190643268, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07720778653194993, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5722045502042965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7252119357629199, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01837798609572172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7807388877787458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.875963420818346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4768648718572555, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5083871697412383, enabled: true}
  - id: 4620
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1361255041621425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.028967542150611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3989815935085066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9699515764424769, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.516469504036548, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.126241802476487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7911061826520177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.521464060843986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.070381707684554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4710632664986336, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5161579738827033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07720778653194993, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11255614728234464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4034203035325725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.505276082374755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7807388877787458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.745837994537867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5814252804815342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5083871697412383, enabled: true}
  - id: 4621
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3430734351524445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5003066939958942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4863259178344501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.187302479465361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9195036360407776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4576463781373747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.684611259840252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.286466210699242, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.202298360227398, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1427659684819105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5161579738827033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3726779849902562, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43216865676668836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5538316897901105, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.505276082374755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5943126396671945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8254724046718596, enabled: true}
  - id: 4622
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3430734351524445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5747133263508991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.963307986627595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.217330724946862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3658229116169769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244235323776092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0761843706341225, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4682914608620692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28297880129266306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9984755954563123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0400089771932621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08187653483419255, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0563267024063852, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.648071991331087, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8189400839860431, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.343258964462738, enabled: true}
  - id: 4623
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2090792183593146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0969201788863644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6772610669603623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3662669088611947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4576463781373747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.684611259840252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.021668922179589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.070381707684554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28297880129266306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.6880335209010955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07720778653194993, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8139644250550103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7350410105513574, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8198953897169339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01837798609572172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3712370650935064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.875963420818346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40749211373712013, enabled: true}
  - id: 4624
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3430734351524445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0704272369029053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6772610669603623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6010126401172844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4576463781373747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5800636953689264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9313781640835646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8975075355680895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28297880129266306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9984755954563123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0400089771932621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7642382389392619, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0563267024063852, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.00015906150954259068, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19667130075431327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4675644568695525, enabled: true}
  - id: 4625
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9207328622106618, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.028967542150611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06481883631448454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5319415462253687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.812921575178394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.484908155768518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5220651664906785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.070381707684554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5107519585407505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.710246190643268, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07720778653194993, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43216865676668836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5538316897901105, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3383706269859246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4059449550551155, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.46818821002491856, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7208059209979092, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5814252804815342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.6480802598003645, enabled: true}
  - id: 4626
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4744882501373389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.023582093359876266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.060090019730051014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.90445308775893, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.217330724946862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6562432070415569, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.286466210699242, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.202298360227398, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1427659684819105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5161579738827033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3726779849902562, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43216865676668836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5538316897901105, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.505276082374755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5121156503526851, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7977876095300129, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0990668883788453, enabled: true}
  - id: 4627
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6789821124129032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0980387628355945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24248751296844648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.312093166225488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7340050614539348, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7084737972716395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.577342343941429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31076164758494773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5107519585407505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5161579738827033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3726779849902562, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2076932434108385, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5538316897901105, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4059449550551155, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.21793054666303757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5121156503526851, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1849170866193573, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5554178375413725, enabled: true}
  - id: 4628
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4744882501373389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0980387628355945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6280002205149279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3243198263847273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.484115562007835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6562432070415569, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.424694449495506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.202298360227398, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5044183378026652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.035637540198311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0400089771932621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5576544554727745, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5538316897901105, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0905261361265487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01837798609572172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7807388877787458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3404810177784794, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5814252804815342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6182543969097827, enabled: true}
  - id: 4629
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.636090173213291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1506365300912327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6280002205149279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.884213566723382, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7908317730685537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8130064835553092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.684611259840252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8685177574982843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.958701333764832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4512229075131028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.035637540198311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44819040960867995, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.26453160192032465, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.409638310719777, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7073120274466358, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01837798609572172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7807388877787458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.44562334201977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6749203343568037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.503359195390073, enabled: true}
  - id: 4630
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4744882501373389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0980387628355945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4863259178344501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4737779875914607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.812921575178394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27435243655339914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5220651664906785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.070381707684554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1427659684819105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.371932511222227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0533246067919355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2561963748888432, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2294894019229314, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7807388877787458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.875963420818346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5814252804815342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6182543969097827, enabled: true}
  - id: 4631
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.713535394681444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1506365300912327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8366651935049787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3316221459262487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7908317730685537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8130064835553092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.684611259840252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8199960795203496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.958701333764832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.822578523861242, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.035637540198311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0400089771932621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6649018950980334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.409638310719777, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7073120274466358, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.36675089169442265, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7807388877787458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.44562334201977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6749203343568037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.503359195390073, enabled: true}
  - id: 4632
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6789821124129032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8480594832892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8977080266015358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.45333776518547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3968000778556662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4576463781373747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.286466210699242, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31076164758494773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28297880129266306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.228586592808059, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0400089771932621, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4105148994991368, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4675389090891695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0563267024063852, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.91017660391249, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.84636546563307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8108609852603128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5814252804815342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.025050444381132, enabled: true}
  - id: 4633
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9645540085825055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.832182471690961, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4908573288944076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.219191221314331, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3970359225164066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4091920321280382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.309291686138416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32975715664795624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.349941523883644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7407253577024162, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0206407424745683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2597225431431016, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.956790011624621, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23995818610016056, enabled: true}
  - id: 4634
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9645540085825055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4738849364134596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4522079402243684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8538591209616055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6160993462135331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8510485140316336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25818588660712505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3279805429915124, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2406654324456485, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6783972180938349, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19605972206405836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9457909137743418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0026744700917958, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3760542921954301, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3113738162808676, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8620732629492522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7923653829916747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1292773792410844, enabled: true}
  - id: 4635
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9511605541698318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.832182471690961, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.616948198043666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3232461946211664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.001615033114868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.229019954413285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3970359225164066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4091920321280382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25818588660712505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1922587006279426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.349941523883644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7407253577024162, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.398336061923364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743587583717257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.956790011624621, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7776981639859643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23995818610016056, enabled: true}
  - id: 4636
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9645540085825055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3414436732004265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2517077756049813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4522079402243684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.289705528229201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8510485140316336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.43416681396750745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8114243254783564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.675449843931055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6783972180938349, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9457909137743418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5548627063449606, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8620732629492522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7923653829916747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1292773792410844, enabled: true}
  - id: 4637
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9645540085825055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.832182471690961, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4908573288944076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7289553068532348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2052133877572113, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7107921895356477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3970359225164066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9616995136473607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.008722382988466781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8114243254783564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.349941523883644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4061571055907298, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8117600901310122, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.689429074507214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2597225431431016, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.410635862362349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9611682408291038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23995818610016056, enabled: true}
  - id: 4638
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.839647283542532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35833044936565295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2517077756049813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4522079402243684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8510485140316336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25818588660712505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8114243254783564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.349941523883644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3186231703528893, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1351406453303245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9457909137743418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11251290838449363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8620732629492522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7923653829916747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1292773792410844, enabled: true}
  - id: 4639
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.602710049642499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.616948198043666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3232461946211664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.756541979613088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7997485076470615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3289516184622583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25818588660712505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8114243254783564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.349941523883644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32203684387205134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.398336061923364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743587583717257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.1873399822061215, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7776981639859643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1292773792410844, enabled: true}
  - id: 4640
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.307094334994847, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4738849364134596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3232461946211664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8538591209616055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3468368637426391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6688699850282591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39098371132550314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21833590607332543, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2406654324456485, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6783972180938349, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6518614100849947, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.398336061923364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.35558930931486615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743587583717257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.1006778584825194, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9611682408291038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23995818610016056, enabled: true}
  - id: 4641
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3719131344200999, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4705684782325586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.616948198043666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3232461946211664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8538591209616055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.623952012673601, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6160993462135331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8213948718729398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25818588660712505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8114243254783564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.022994748487933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32203684387205134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.24963018120514394, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7846679898709549, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.1873399822061215, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7776981639859643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23995818610016056, enabled: true}
  - id: 4642
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9645540085825055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4908573288944076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.219191221314331, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2967648092503326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4091920321280382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0635141182537396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32975715664795624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.349941523883644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4114212592889994, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8992552052369833, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9457909137743418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.597911059462167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.956790011624621, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7923653829916747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.02499173141857325, enabled: true}
  - id: 4643
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9645540085825055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4574785587766168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6601425000983812, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0714372665862926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1442587047423054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25818588660712505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8114243254783564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.349941523883644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6783972180938349, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.26033102809404773, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.014588126121709961, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8620732629492522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2895900041677548, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1292773792410844, enabled: true}
  - id: 4644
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8318214230644454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1718249619415824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45082991972954417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7939118854535563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.036476466865315915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25818588660712505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8114243254783564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.349941523883644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32203684387205134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6238259962575707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9457909137743418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743587583717257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8620732629492522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7923653829916747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1292773792410844, enabled: true}
  - id: 4645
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9645540085825055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2517077756049813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4522079402243684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.280076534906406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.35960272010059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8510485140316336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25818588660712505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8114243254783564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.349941523883644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6783972180938349, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4070131990781055, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9457909137743418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5823273893163572, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8620732629492522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7923653829916747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1292773792410844, enabled: true}
  - id: 4646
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.234642212546821, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4738849364134596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4101560041358358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4394224634861117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7997485076470615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9330471512163546, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17488593506499128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32931043513497854, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2406654324456485, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32203684387205134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.398336061923364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03336696682691942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0755027534529598, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.1873399822061215, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9611682408291038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1292773792410844, enabled: true}
  - id: 4647
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.736208775445984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5061389934933608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9721383309114764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.089072001892686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8299369563869732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1302198430164585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9225288575410804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0994137911171531, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1791992170403922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32362677616851004, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2550948901532961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4372939797599204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.601410564304425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4648
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.736208775445984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0105358245531334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9721383309114764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.6552096234131355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0618086024432203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34401127499525824, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1302198430164585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9225288575410804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0994137911171531, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1791992170403922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32362677616851004, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2550948901532961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4372939797599204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.601410564304425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4649
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11152610696418905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27614383329184594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.001699122982024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7228398457437206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09866991113068169, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1336450849794386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1822058981162966, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.446369261836411, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9253780765198535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.705684161022285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11287172004178431, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9376320142566301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42022830497521224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9640573389498992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09358983814387956, enabled: true}
  - id: 4650
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11152610696418905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.228701225615353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.132284117862042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5061389934933608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3384209743746158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.089072001892686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1302198430164585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9225288575410804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.446369261836411, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9820918300070609, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0284484276561012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32362677616851004, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08898692676097308, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4372939797599204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.601410564304425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09358983814387956, enabled: true}
  - id: 4651
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7366866227426985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47800257502124893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9721383309114764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5655888805774736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.089072001892686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8299369563869732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1302198430164585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9088937968708777, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0994137911171531, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1791992170403922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39805831767617056, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32362677616851004, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2550948901532961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4372939797599204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0045709518210866, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4652
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9535819039089608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5061389934933608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9721383309114764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.089072001892686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6766384540096595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1302198430164585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.742269766912076, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0994137911171531, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9976344161009824, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32362677616851004, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.970517566307723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4372939797599204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.601410564304425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9331938922658548, enabled: true}
  - id: 4653
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2982872540232411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6899224839626137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5061389934933608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9721383309114764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6167493379982153, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.089072001892686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8299369563869732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1302198430164585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12553330535613627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0994137911171531, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1791992170403922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32362677616851004, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2550948901532961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4372939797599204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.601410564304425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4654
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.736208775445984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5061389934933608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9721383309114764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.089072001892686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8299369563869732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1302198430164585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13882704849841643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0994137911171531, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.05101403533159443, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17387663137123738, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32362677616851004, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2550948901532961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3460945543961488, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.601410564304425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29173854078268585, enabled: true}
  - id: 4655
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1377444357092368, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.444459120462522, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25085937645608514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9721383309114764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.089072001892686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0524527450680776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32378553959118594, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2699853278862423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.446369261836411, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.429669718875474, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0284484276561012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061384780297613906, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9376320142566301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4372939797599204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.601410564304425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20157920482116765, enabled: true}
  - id: 4656
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4258004287468309, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.231936309065554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.736208775445984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.755680793305906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6846902303388671, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.089072001892686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3789873489789821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0637053113351091, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1302198430164585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9225288575410804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23397465331332398, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7331005931889709, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32362677616851004, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2550948901532961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4372939797599204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.601410564304425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4657
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.29512462678100415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24205253344003835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6812016854597851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3384209743746158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4561362414415977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0919402625648325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2699853278862423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.446369261836411, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4330274711358686, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44705479459075936, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4584444399333822, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9376320142566301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7507003458649997, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2535963919762865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09358983814387956, enabled: true}
  - id: 4658
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.090390832061565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5061389934933608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9721383309114764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3837655481913362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8299369563869732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9971294798363639, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1302198430164585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9225288575410804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0994137911171531, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1791992170403922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32362677616851004, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2550948901532961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4372939797599204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.767156401148521, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4659
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8733130034299071, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12570997072381362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1700719127170989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.736208775445984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5061389934933608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7862224887896055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.089072001892686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8299369563869732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1302198430164585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9225288575410804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0994137911171531, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1791992170403922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9153082784691702, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32362677616851004, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0395172250278701, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4372939797599204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5270642172426057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4660
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11152610696418905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27614383329184594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.001699122982024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34052978190837546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3384209743746158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2521649709855154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.089072001892686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0919402625648325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7275329781324322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0994137911171531, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9253780765198535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0284484276561012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11287172004178431, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2550948901532961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4372939797599204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9640573389498992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9772895779497535, enabled: true}
  - id: 4661
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30611812395340476, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27614383329184594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4958574818802681, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3384209743746158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.056135721841623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0919402625648325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2699853278862423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23883505719176126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.161729307077601, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0284484276561012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8906735641019241, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9376320142566301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09718500385850903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9640573389498992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09358983814387956, enabled: true}
  - id: 4662
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2620052558301644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5965437742246475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1768417673164127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9721383309114764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4955015259992175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8299369563869732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1302198430164585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9225288575410804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0994137911171531, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1791992170403922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3920543514729367, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32362677616851004, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2550948901532961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7564240160265298, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.601410564304425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4663
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7732318062693403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.396147310853612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.57644741047195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7711250361635824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.089072001892686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.920710021265715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5704598065051631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1302198430164585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9225288575410804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0994137911171531, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1791992170403922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32362677616851004, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2550948901532961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4372939797599204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.601410564304425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4664
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9387083046110172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.736208775445984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8875291430124779, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2640367066867817, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.089072001892686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22895022204754337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4479292752112883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1409877605722856, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.024213842268445793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9253780765198535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0284484276561012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4184508598811834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2550948901532961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4372939797599204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.970841433586136, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09358983814387956, enabled: true}
  - id: 4665
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34049892627391765, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0225165099022688, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.736208775445984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9721383309114764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.514360017913102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8299369563869732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5427066327492888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2699853278862423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0994137911171531, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.612744011857944, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6909717698359028, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.646970719855054, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2550948901532961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5490287112962307, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9640573389498992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4666
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.642524143486292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.841508282232331, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27614383329184594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.751206770533721, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7913471640921556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.32815889676213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0919402625648325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2699853278862423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.446369261836411, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9253780765198535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.027125948743708328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2550948901532961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42022830497521224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9347732235233159, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09358983814387956, enabled: true}
  - id: 4667
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11152610696418905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9556566939951765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27614383329184594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5442586878951783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3384209743746158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0919402625648325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11905737294304197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.446369261836411, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9253780765198535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0284484276561012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11287172004178431, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9376320142566301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5608847355823079, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9640573389498992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09358983814387956, enabled: true}
  - id: 4668
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11152610696418905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.808087680696101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27614383329184594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3780009191753972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.452025746540251, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5597978855302616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0919402625648325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2699853278862423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09427358398140828, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43798193523678725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0284484276561012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11287172004178431, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9376320142566301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42022830497521224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9424513539484046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09358983814387956, enabled: true}
  - id: 4669
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.736208775445984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5061389934933608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3620416201180836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.089072001892686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2799919188780047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1302198430164585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9225288575410804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08241908871160042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1791992170403922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32362677616851004, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2550948901532961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4372939797599204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.601410564304425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8034691458114638, enabled: true}
  - id: 4670
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11152610696418905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27614383329184594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.001699122982024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06393351574632045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.263278430770467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.169070926123093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8057594295411041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0919402625648325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2699853278862423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.446369261836411, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9253780765198535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3519357051343786, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11287172004178431, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18306951821076012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42022830497521224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9640573389498992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7025667720831523, enabled: true}
  - id: 4671
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2035784037888075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6625136672686752, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9721383309114764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.089072001892686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8299369563869732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1302198430164585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4261305682333303, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11419504697363103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9253780765198535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32362677616851004, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0382683841098492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4372939797599204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9640573389498992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09358983814387956, enabled: true}
  - id: 4672
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11152610696418905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06824420710556184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8461119269765613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19480743976765386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3384209743746158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023325628693498246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0919402625648325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.934694146857026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08807576709286069, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9253780765198535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0284484276561012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26785154115867305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9376320142566301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42022830497521224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9640573389498992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09358983814387956, enabled: true}
  - id: 4673
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5648864158359514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.736208775445984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4056445410822513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28397008184047356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7428336044233271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20272323640650436, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1791992170403922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2673405643074791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2355436636001562, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9501351836754746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9542863086849075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4674
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25629384915205433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5648864158359514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7403576341675828, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.736208775445984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.869826186588578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4056445410822513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6694235592499214, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7428336044233271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20272323640650436, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.840458094472407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9620063210907255, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5341078349010896, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2355436636001562, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9501351836754746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2817095285763083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4675
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3834505126753105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.691454410706064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1435791817293728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9204494776952563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7618801948484629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5683410835808087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12251868051891268, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07599060215267858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1864790490331703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5341078349010896, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.25984343157185597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8074525830696593, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5863701167354753, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4676
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0662156395383877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.012234022728426316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1094140201318587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.634286768750759, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14655653271546143, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1893507654395375, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1864790490331703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.390243811426196, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8409438525924502, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5456472751091417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9884707334587368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4677
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5648864158359514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7349444388574553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5860878492887537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3636397322518847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4056445410822513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28397008184047356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23135766907659872, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1672135481373132, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9944377221942244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2673405643074791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2355436636001562, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9501351836754746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9626650158806422, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4678
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6527580293487618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6977140146480887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0261873050103374, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24533515704593345, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3356109662487574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1264857034126758, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5341078349010896, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8409438525924502, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8074525830696593, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2817095285763083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4679
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5648864158359514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6513278269651999, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.736208775445984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42050978879426854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4570797107903881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28397008184047356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7428336044233271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.26288953880182675, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.091321232540185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2673405643074791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2355436636001562, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9501351836754746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9542863086849075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4680
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5648864158359514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4413672970721023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.865336953094345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12277316213503409, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2019854735624238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4056445410822513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28397008184047356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1179637691349935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6324013533914907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1864390802501668, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4994932884869059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2355436636001562, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9501351836754746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6213803491219593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4681
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0557991192102012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5648864158359514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.736208775445984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8412275481808977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7753692260793945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0185236827470423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6233923958966769, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4056445410822513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28397008184047356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9501169983278082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20272323640650436, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.64341352288462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22791330008939392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2673405643074791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2355436636001562, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07668102221121942, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9542863086849075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.819334169670444, enabled: true}
  - id: 4682
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6527580293487618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19712827939925925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7428336044233271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02095983943971269, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1864790490331703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5341078349010896, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8409438525924502, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15522165429296875, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2817095285763083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7081100372974959, enabled: true}
  - id: 4683
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8224954016648497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1061880229600147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7428336044233271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02095983943971269, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1864790490331703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5341078349010896, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8409438525924502, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8074525830696593, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2817095285763083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7469749363599731, enabled: true}
  - id: 4684
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5648864158359514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.736208775445984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.691198210748138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6447567594409385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1055774009610357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.911347728403971, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.268635302341551, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1791992170403922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.37060785698729926, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2673405643074791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2355436636001562, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8570940360417354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9542863086849075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4685
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5648864158359514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6527580293487618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0828104173111919, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28397008184047356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7428336044233271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02095983943971269, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.710636366594724, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2355436636001562, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8074525830696593, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9542863086849075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.961507621661053, enabled: true}
  - id: 4686
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23970315832103017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6527580293487618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1617703900381575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4170167579519073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7851068118668794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02095983943971269, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1864790490331703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5341078349010896, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23121812545677511, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8074525830696593, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.104638349362512, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4687
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5648864158359514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.998454855506421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.425070345328338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4056445410822513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8783886898147724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7428336044233271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20272323640650436, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2725708541323575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.07762434766225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8041027801651364, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2355436636001562, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9501351836754746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9542863086849075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4688
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.594120286371938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46753313588607665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8427966133538334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4056445410822513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9733439442764902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20272323640650436, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5341078349010896, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8409438525924502, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9501351836754746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9542863086849075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6359963715922407, enabled: true}
  - id: 4689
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0538803683976838, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6527580293487618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7640135750831698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7428336044233271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02095983943971269, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1864790490331703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5341078349010896, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.483138755913592, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8074525830696593, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2817095285763083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4690
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1168233992242547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4056445410822513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15295190921022006, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7428336044233271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.34004292810038517, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20272323640650436, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5341078349010896, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7383457352554919, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9501351836754746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2817095285763083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4691
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6527580293487618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4686252573191716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9225674670043924, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02095983943971269, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1864790490331703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5572155932081005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8409438525924502, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3120468487663635, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2817095285763083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4692
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6527580293487618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7619556872589851, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7428336044233271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.861897052675793, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02095983943971269, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7187800803623485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1864790490331703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09007600886320094, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8409438525924502, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8074525830696593, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5329775858214609, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9220511841095428, enabled: true}
  - id: 4693
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5648864158359514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8601677774041883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2344117296549004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5049289334277092, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05577607622938768, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7428336044233271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02095983943971269, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1791992170403922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3660710713512254, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2673405643074791, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2031190681701256, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9501351836754746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9542863086849075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17852343768033963, enabled: true}
  - id: 4694
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5648864158359514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.736208775445984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35270333970746753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4056445410822513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28397008184047356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7428336044233271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31232858924495077, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20272323640650436, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1791992170403922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0983204371172217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7075896795770156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9501351836754746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9542863086849075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 4695
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2820993089832369, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.38388740969873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9423851333977722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4168705207583385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9389673774109887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3384209743746158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8084409875003593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.722317687294748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8757432494901864, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30889549760032065, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.574112541854922, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11086790346234897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9253780765198535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9213834023540796, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.738863395580192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8645717584619005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2226136836088389, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1113256979684465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7965543717772603, enabled: true}
  - id: 4696
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19762950502484122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4367442210125625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6116081592041787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4168705207583385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9052552778508806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3384209743746158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8084409875003593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.722317687294748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27233880591544457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8757432494901864, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30889549760032065, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7935893661128073, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11086790346234897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9253780765198535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7530687983318969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.738863395580192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9829278631751581, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2226136836088389, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1113256979684465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1439192705274501, enabled: true}
  - id: 4697
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9422632926175984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.861246083430063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5062092360913459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9052552778508806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3384209743746158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8084409875003593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.722317687294748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8757432494901864, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30889549760032065, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.152041103632204, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11086790346234897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9253780765198535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1350328854429095, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.738863395580192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9829278631751581, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8965919551241857, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1113256979684465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7965543717772603, enabled: true}
  - id: 4698
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396375142931137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6427535097699204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1899776909831106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.725864471756192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12931305224404022, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8068981417639203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.7805607635945355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4512229075131028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.05689492704526, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.236009714103453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06583067971847528, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9715131095556866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7073120274466358, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505024916800912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27473648756063884, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18474417255904463, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.484690911819758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5083871697412383, enabled: true}
  - id: 4699
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396375142931137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.184489276255649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.34764295338035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9123049148751954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.816121745965573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4512229075131028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9515894227787185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6688666514086137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2816118177241196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16555505278729132, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505024916800912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27473648756063884, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18474417255904463, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5814252804815342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5083871697412383, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 5
    created: 0
    members: [4600, 4604, 4605, 4606, 4607, 4673, 4674, 4675, 4676, 4677, 4678, 4679, 4680, 4682, 4683, 4685, 4686, 4687, 4688, 4689, 4690, 4691, 4692, 4693, 4694]
    representative:
      id: 4506
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.745767803398999, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.13718893135215882, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.759398770305864, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5380269183830988, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5544169599493897, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.0375024495930483, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.44740583433920317, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.2673405643074791, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.2355436636001562, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7111491077817645, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7549311105380792, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.0275506151852285, enabled: true}
  - id: 44
    best_fitness: 10
    last_improved: 33
    created: 29
    members: [4610, 4612, 4613, 4614, 4616, 4617, 4618, 4619, 4620, 4621, 4622, 4623, 4624, 4629, 4630, 4631, 4632, 4699]
    representative:
      id: 4550
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.3430734351524445, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6280002205149279, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.928967998330038, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.684611259840252, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.2488108710617887, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.958701333764832, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9540330693661367, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.035637540198311, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.0400089771932621, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8139644250550103, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.01837798609572172, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0235250418094153, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.914169314298365, enabled: true}
  - id: 51
    best_fitness: 10
    last_improved: 38
    created: 33
    members: [4633, 4634, 4635, 4636, 4637, 4638, 4639, 4640, 4641, 4642, 4643, 4644, 4645, 4646]
    representative:
      id: 4582
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.3719131344200999, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8206591842325197, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.872080599347498, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6020276872063719, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.8313635098071266, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.602680954735677, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4975821097651697, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8510485140316336, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3283154440255307, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6712654348326327, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.2708391324073225, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6783972180938349, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8894271615875475, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.7251399929520197, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.30358192040348303, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.16408805204197677, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8743587583717257, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.8620732629492522, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9611682408291038, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.23995818610016056, enabled: true}
  - id: 62
    best_fitness: 10
    last_improved: 45
    created: 42
    members: [4647, 4648, 4649, 4650, 4651, 4652, 4653, 4654, 4655, 4656, 4657, 4658, 4660, 4661, 4662, 4663, 4664, 4665, 4666, 4667, 4668, 4669, 4670, 4671, 4672]
    representative:
      id: 4519
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7638357461558014, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.33071089889614097, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.8930765319021066, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.4687878190115145, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.37253429510331587, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5856470124623228, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.16941061801155397, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4132509606583004, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.8718334593598442, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.45455079442998225, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.2643435517937924, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.2848174287571028, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.23402544759205063, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9376320142566301, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.42022830497521224, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.07511986841203604, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.515885410861387, enabled: true}
  - id: 64
    best_fitness: 10
    last_improved: 45
    created: 42
    members: [4611, 4628, 4659, 4681, 4684]
    representative:
      id: 4517
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6100286019112446, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.5648864158359514, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6274159889953388, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.736208775445984, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6424842682613746, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.36411977268989176, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8256718310320974, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.4056445410822513, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.28397008184047356, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7428336044233271, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7102533272182834, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.20272323640650436, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1791992170403922, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.2673405643074791, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.2355436636001562, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9501351836754746, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9542863086849075, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7638038857519907, enabled: true}
  - id: 68
    best_fitness: 1.0088925335286387
    last_improved: 45
    created: 45
    members: [4695, 4696]
    representative:
      id: 4539
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6325884622139052, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.969586274924061, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.6430727522756987, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.7034762411724778, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.474288441433533, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.9205091051667216, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9327088077547041, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.678558516782404, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5687188824583334, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5212123587973903, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.612883542176784, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.08056768723445185, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.590775268191869, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1610881135204665, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.4927732290600219, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.785107969696596, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9829278631751581, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.746011275643426, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.0311689493001905, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.567556632968166, enabled: true}
  - id: 71
    best_fitness: 0.4279334610476873
    last_improved: 45
    created: 45
    members: [4615, 4625, 4698]
    representative:
      id: 4557
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.60269397522409, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.541764805551527, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.746829790836652, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.9076314295017087, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.684611259840252, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5220651664906785, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -4.070381707684554, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9540330693661367, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.035637540198311, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.236009714103453, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3586837013929656, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.1223830397382772, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.01837798609572172, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7807388877787458, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.3017620152815916, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5814252804815342, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.5083871697412383, enabled: true}
  - id: 72
    best_fitness: 0
    last_improved: 45
    created: 45
    members: [4627]
    representative:
      id: 4570
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.3244348220127504, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.1444196726760336, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.47093451874451786, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.884213566723382, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.9032725432502775, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.3885007199962667, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8602945534688136, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.711184536874514, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.728361687255513, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8245268146420022, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.2366010827208855, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5079700323936542, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.353103704595069, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5030931226539475, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7073120274466358, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6559547848256225, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8045498687083996, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.44562334201977, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8936299772934003, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.5083871697412383, enabled: true}
  - id: 73
    best_fitness: 0
    last_improved: 46
    created: 46
    members: [4601, 4602, 4603, 4608, 4609]
    representative:
      id: 4601
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.14192223538918908, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.08053263531550692, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6855676378882347, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.28655507525372803, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8985271788174543, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.19528416539249238, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6990806858415197, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.050512498575408626, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7054197955862753, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.192664949104774, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.23859125561071848, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5920284260532701, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7018868561449665, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.35975833642376415, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.364440543168728, enabled: true}
  - id: 74
    best_fitness: 0
    last_improved: 46
    created: 46
    members: [4626]
    representative:
      id: 4626
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4744882501373389, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.023582093359876266, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.060090019730051014, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.90445308775893, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.217330724946862, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6562432070415569, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9257149768319664, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.286466210699242, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.202298360227398, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.1427659684819105, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.5161579738827033, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3726779849902562, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.43216865676668836, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.5538316897901105, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7663295828591159, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.505276082374755, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0056971680603886, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.5121156503526851, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7977876095300129, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.0990668883788453, enabled: true}
  - id: 75
    best_fitness: 0
    last_improved: 46
    created: 46
    members: [4697]
    representative:
      id: 4697
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.9422632926175984, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.281758661477344, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.861246083430063, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5062092360913459, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9052552778508806, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.3384209743746158, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8084409875003593, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.722317687294748, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.085587168657674, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8757432494901864, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.30889549760032065, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.152041103632204, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.11086790346234897, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9253780765198535, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.1350328854429095, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.738863395580192, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9829278631751581, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8965919551241857, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.1113256979684465, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7965543717772603, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 458
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3501765543416424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6527580293487618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5932731543439327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28655507525372803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19528416539249238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6990806858415197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.050512498575408626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44740583433920317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8418545659053607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5920284260532701, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7018868561449665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0026652226198923823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0275506151852285, enabled: true}
history:
  - [0, 0.755371037383564, 0.007598998639916452, 0.0751546427074745, 0, 67, 5, 6, 20, 0]
  - [1, 0.8202174319568203, 0.016912241444670205, 0.1107857510568161, 0, 103, 5, 6, 20, 0]
  - [2, 3.7933975913601827, 0.054244710201046216, 0.39166249155061683, 0, 258, 4, 6, 20, 0]
  - [3, 9.999937510772849, 0.16129312990291278, 1.0662539091035919, 0, 362, 4, 6, 20, 0]
  - [4, 10, 0.21634342975586957, 1.399500479423599, 0, 458, 3, 6, 20, 0]
  - [5, 10, 0.38018443902283944, 1.7420754163225771, 0, 532, 4, 6, 20, 0]
  - [6, 10, 0.4083885826809936, 1.6106626601249994, 0, 600, 5, 6, 20, 0]
  - [7, 10, 0.22154364977114505, 1.1532920525149526, 0, 700, 4, 6, 20, 0]
  - [8, 10, 0.4153998021323405, 1.6138041106418377, 0, 800, 6, 6, 20, 0]
  - [9, 10, 0.8382931309757343, 2.3336554619101135, 0, 900, 4, 6, 20, 0]
  - [10, 10, 0.524332204158713, 1.4429081564989612, 0, 1000, 3, 6, 20, 0]
  - [11, 10, 0.4166411860293785, 1.5163038107774969, 0, 1177, 2, 6, 20, 0]
  - [12, 10, 0.3517157167389676, 1.3441643522388749, 0, 1200, 2, 6, 20, 0]
  - [13, 10, 0.41263856563812723, 1.5389021766498097, 0, 1300, 2, 6, 20, 0]
  - [14, 10, 0.3609015791502298, 1.5996998183197217, 0, 1400, 2, 6, 20, 0]
  - [15, 10, 0.3363181769798139, 1.458713330623147, 0, 1500, 4, 6, 20.01, 0.01]
  - [16, 10, 0.455250900164726, 1.706975135919448, 0, 1600, 5, 6, 20, 0]
  - [17, 10, 0.3614124184564401, 1.5906382457607688, 0, 1700, 8, 6, 20, 0]
  - [18, 10, 0.3690835142979143, 1.4635967545530517, 0, 1800, 8, 6, 20.01, 0.01]
  - [19, 10, 0.5971386710606261, 1.8437750998651852, 0, 1900, 4, 6, 20, 0]
  - [20, 10, 0.5704186554902146, 1.7729340589905183, 0, 2000, 4, 6, 20, 0]
  - [21, 10, 0.6113058942218434, 1.9483509976483615, 0, 2100, 4, 6, 20, 0]
  - [22, 10, 0.6491518868562552, 1.9953133765558524, 0, 2200, 6, 6, 20, 0]
  - [23, 10, 0.6480886015180732, 1.9744463543321606, 0, 2300, 5, 6, 20, 0]
  - [24, 10, 0.48595604496476297, 1.5555044412611305, 0, 2400, 3, 6, 20, 0]
  - [25, 10, 0.5469710015277625, 1.60422765707953, 0, 2500, 5, 6, 20.01, 0.01]
  - [26, 10, 0.8060465691438055, 2.1055770249355548, 0, 2600, 3, 6, 19.98, 0]
  - [27, 10, 0.6294947797627585, 2.14142133337376, 0, 2700, 6, 6, 20, 0]
  - [28, 10, 0.5788024011471852, 1.8066211291106389, 0, 2800, 7, 6, 20, 0]
  - [29, 10, 0.5312970897711378, 1.8712593241798632, 0, 2900, 5, 6, 20, 0]
  - [30, 10, 0.652538574785207, 1.8796873740418378, 0, 3000, 6, 6, 20, 0]
  - [31, 10, 0.5517692018143229, 1.5991100987297306, 0, 3100, 7, 6, 20, 0]
  - [32, 10, 0.44870800923206283, 1.7622293930244608, 0, 3200, 6, 6, 20.01, 0.01]
  - [33, 10, 0.5490974703108045, 2.0023809004207087, 0, 3300, 8, 6, 20, 0]
  - [34, 10, 0.7774458321675988, 2.49712470513567, 0, 3400, 7, 6, 20, 0]
  - [35, 10, 1.3818542860202365, 2.907894914129736, 0, 3500, 6, 6, 20, 0]
  - [36, 10, 0.9708348583024582, 2.520092386693064, 0, 3600, 5, 6, 20, 0]
  - [37, 10, 1.1593791765983963, 2.72044873642288, 0, 3700, 6, 6, 20, 0]
  - [38, 10, 1.6271685246086582, 3.2992682392140367, 0, 3800, 6, 6, 20, 0]
  - [39, 10, 1.0684973404316898, 2.700854763606087, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 1.2878517867744095, 2.96857653745454, 0, 4000, 9, 6, 20, 0]
  - [41, 10, 1.0011497428136535, 2.6772239776032265, 0, 4100, 5, 6, 20, 0]
  - [42, 10, 1.4790640788447262, 2.93206480500047, 0, 4200, 7, 6, 20, 0]
  - [43, 10, 1.2398376267770594, 2.6672031558359124, 0, 4300, 9, 6, 20, 0]
  - [44, 10, 1.4499575149624528, 2.8737717174148516, 0, 4400, 6, 6, 20, 0]
  - [45, 10, 1.2682494388796244, 2.8120604541595156, 0, 4500, 11, 6, 20, 0]
# checksum fnv1a64 817f481f608ad42d
