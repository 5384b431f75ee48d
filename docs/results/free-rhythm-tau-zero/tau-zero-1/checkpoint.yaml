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

rng: 13982596345198087529 3784884239254200604 17626766214980436822 17341108460181882143 11961028649733071360 13199842505909312760 11739888818935175637 3390847164298870222 15949882768474978271 8097712461724154194 10512726888125880516 14095779953788303499 14360409576204586322 17208088039549075245 3821599520118097083 3960070018467246384 3021751613772459056 16951552927744669456 1541446684221704113 3359805866856390980 16626330620950462619 12648434366909127593 10980654290418988483 12227191692144601617 178377072973703063 9646779288592212976 17216825754641488051 7531954558288675659 2469424115196836926 10495966568856087083 5778884472697713066 9868196616802183030 6579569461674415860 1351792627721655094 4106500004640483744 17983155419495350960 17417122512901229988 15222621560764012560 4473949363736318853 511537061458551053 3771549151983848754 5189857344236045153 853637337687120517 15343057024300610208 1863485710674538959 12954298170704026380 6818103769978801006 13071750068717030375 1045507554512765475 10374839871655008291 4901582388757811974 13173930064924336312 7413584203197707735 2166298793658536114 5764796915758968702 12869526401098860391 3799769997742990651 8053939498155053234 6152111109236515 14578810653618445171 5020075106244824301 11413851891341527681 13176256916939945571 6996276964125291551 15092768587318389080 17914211794631976214 9412588657974123259 11217373554615891748 3821337611986517869 9409096979554947279 16095644930101340235 7585587450291319711 11881069840397678659 6453277347943297781 5659616220751333807 5663130165072667786 16299616826268624328 18297411627860280352 5490004891009750102 12449896541093780916 7269338965158426354 14502560985061942559 12238942664918291491 3744352254419112715 5919184958216666628 8768403637537723843 8529080292725381502 4793798269189171964 8472985105387878032 8511444189125200340 171371165874834831 14564851254685980176 17152826874810209611 9719487859473479050 1883319370655401972 10280547191366272624 4721427290789914332 8811920558213960293 14325318898275205482 8770539409720429140 3418523494556114818 5940253264952934223 14777371155263243109 16013098846372779749 12657149100064846567 15302521148412613910 4257144179957852100 15442901434576892975 265305861933394344 11726459327348229069 9139477548423258289 11976675095546697575 13890754391392875422 10940381679885080959 149575717612103103 10681019917029804373 14227498344554960930 12396045063097348396 14559689350225437154 15801231345390570327 763693453372211523 18130871235073502473 6358905078389615233 7465025828898254030 2834206548768472579 7664385195849195043 6944133225058458253 18372327115779476369 8644264569475939055 3340022436834387080 12475945787824894477 15763450127888756244 4648630051016622113 10650665419869259917 9674250840002089343 16756326673937830197 6838800767506635544 16450104776747763925 9008535868561847748 4703445610216007234 2033234352641067518 11881147364960686109 7865308274522928152 12095817789779803968 12825887905111299329 17353988513119483746 8355662181222675959 2701533510407324424 3879074170736492247 9967249483940517356 8412364272790440102 16408018113337338509 5878969176012977232 5934916417464688976 4215922171651911573 13694083536004445709 10345198888774604709 4561965885689248021 11327694036590801175 2924470109084298297 10462553258544277097 10626852634504299038 12493557194004891433 14129695913442206905 3480086963963159757 8283667701706180476 11203629537817466045 17646759252477887920 16992862609281592273 17362548797146276817 7564827618219923804 18228145754946225461 5302687884722651253 10698069982384819500 6208312430999508821 11079834104201794707 6324602157836071309 15102421951387802458 51963071289240579 15231964850332319290 14023826313852849819 14474869325844178869 15180501809576094508 7558378428161933358 10560453867204857930 9294285970556668516 15221962610774070105 17868315358632448023 1784523829703376964 2019276632408995971 4580744771907886233 13791487755432718160 2562284390500296516 6385158806885288404 15921114300359232487 15639010590114889099 16964114394514929204 17504338281971672180 15548560136635368976 3085335943211582439 3107761876467088273 13353820045228652432 12107694030545515499 17482980651978675794 1402603959581791898 10819938843596839727 18243182342643931447 7842717753222483719 11604866917409755704 5263111010493638464 8729942054492160133 2866941779615895775 18168203666968269608 11611962392192675622 6728590761928352589 820565051739416271 10831343810818451977 4650934825780468287 16927327956048045001 3085837162820691805 9909001640780879113 17411171374336900893 13732218073984020983 16799243780981728809 9378466305692119885 7531199905691972957 513507269575963940 11711215469492851810 9009090990807608732 17756074808592396525 6895426004491757486 14061381511639912160 12865902910479573762 14724214368262786303 1733519012737076779 2219401708599252844 8529170289459126208 15153362754989615209 3531119600743176328 10458456767083536401 9535841135966308666 1164164014271860451 7673979438530188346 8988450284947386818 1189200374288955498 5311395710040497378 15855765719076382834 12738315346325548128 5829532212805886254 16912975764367758576 7410420259334268788 11024902094786009176 16775509151825162281 12135324147399271042 2491331296639990992 4071610007488621771 10094965175950278693 3257623986477176651 4020985075467298055 12942887552969402482 11924872879006643206 12059283891152622513 4711160875335776092 3993296253221812830 3760340726356094629 11977793862687207588 4986637252361555929 2201335148039508127 17832576056770041353 11605066016625842834 12977044360975862195 6814309798973417312 14572097754731617943 5229773423402171138 7562901467877536073 16688621641870334472 15945839383917197824 3881368739668600379 498669940758852923 741546671570956803 11472671386868830370 4480590381161520576 17781187366329471612 13277473814530576129 7668009461890268503 7149909492085693767 7189543759440386025 1443220352794496169 8980725031592073614 15474126188975595687 114977388647958478 5342319338310093125 807173229794937028 13758307429773033337 4674605940140228439 6156583659305209154 16114726820666720207 16996755520759376005 12323581880014706549 15995425830599095623 18359995599515059543 7287446005456698148 3061473393357921881 13172547268216450626 14005925127132701336 8781033799975498329 9293171508779008852 13802006971027671040 17353784210681758850 11571221670913020754 15621858988821936704 6344182528641689936 262
next_genome_id: 10100
next_species_id: 134
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 13, 28], [0, 14, 30], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [1, 12, 26], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 5, 21], [10, 8, 23], [11, 7, 25], [12, 7, 27], [13, 6, 29], [14, 8, 31]]
  splits: [[0, 6, 13], [0, 8, 14], [1, 7, 12], [1, 8, 10], [2, 5, 9], [3, 7, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.266134798956344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4628915531186035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137156829989044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6046468763380679, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6596929372912174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4987986685260712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7465869344835716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.748145701671334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2626041652209973, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34859423128097194, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42030356722074125, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4264936583870915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5757592817321457, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8375938509703222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8203907303303899, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0999102540923338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6489215180387375, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.122785071601922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8849757101734275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24952337355723375, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3450893277196518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02538272198138486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8378914276004271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2299914270393042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7061390232151573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3812139397490958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21763649582990763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48425419124116614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0342524684669923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20361038383208957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9071719168492725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8005025658738738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.41188353492108276, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.071405775857402, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2712586105570485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.600353789062503, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17335717772244005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7772942992815366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7092139849652876, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7690687953590583, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.266134798956344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9902959902938187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8378914276004271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2299914270393042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7061390232151573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3812139397490958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7465869344835716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0398235075333377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0342524684669923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34859423128097194, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42030356722074125, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8005025658738738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9637862226613505, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8375938509703222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2712586105570485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.600353789062503, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17335717772244005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.122785071601922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7092139849652876, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.625881240272397, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7138501509512536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1779486349315055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137156829989044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5823900851817738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6478912497388595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5787960874219844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1007620044527362, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4978384413422596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2626041652209973, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.239333472326255, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42030356722074125, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.356648729305566, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6413604661671329, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0476980763746675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.45216261628385446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3304891322548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.794888979210046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8180048379041305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5995034972439612, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7055647529124476, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.266134798956344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04687923213317696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8378914276004271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.372076447659915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9500082153462455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7690741532220322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.498695818737857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.585910142184407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33805615625503194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.239333472326255, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.46817090040651355, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8005025658738738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30577751290780353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0476980763746675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2712586105570485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7567863755202815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17335717772244005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6199243396391987, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.029718147947479, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7055647529124476, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6860870961481724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.058777804741455573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137156829989044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6046468763380679, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3380471765273064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3812139397490958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8098609289047435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.623600584512914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.375533780942475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34859423128097194, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42030356722074125, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.010847148513961513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30577751290780353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.071405775857402, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8203907303303899, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25621539434786555, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17335717772244005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5727925938839036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5589745809043334, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24952337355723375, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6860870961481724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2683859469590684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8378914276004271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6046468763380679, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9500082153462455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3812139397490958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7465869344835716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2189403975607372, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6241136252056079, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34859423128097194, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42030356722074125, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8005025658738738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30577751290780353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1791176786994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2609075521713239, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5639153991443209, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.01856343978467323, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.122785071601922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7092139849652876, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.838599874043722, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.266134798956344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7476006680751519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137156829989044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6046468763380679, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6596929372912174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4987986685260712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1457991493936466, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.748145701671334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2626041652209973, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2990112087640737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1383711771187506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8173368485734434, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.41188353492108276, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.516894534831315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8203907303303899, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0999102540923338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17335717772244005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.544834929510329, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8849757101734275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8820049767062712, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6860870961481724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4082259766814221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8378914276004271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2299914270393042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6584319500331353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3812139397490958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5521413012695863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09860335624761603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5710624876489385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2990112087640737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.026988367382026368, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8005025658738738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.41188353492108276, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116388309136425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2712586105570485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3386904990306707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2569301979632332, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7772942992815366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9735830649603007, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5921657034136572, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.266134798956344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9731369441425414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137156829989044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.342952730003366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6596929372912174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5787960874219844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7465869344835716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5159770258068679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2989534061699062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34859423128097194, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42030356722074125, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4264936583870915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34749233345720576, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1182345665908313, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2609075521713239, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5639153991443209, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.794888979210046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.122785071601922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.14260291966343, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4348647578815982, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8425734527601109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02538272198138486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8378914276004271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2207329539541915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9500082153462455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3812139397490958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3196385418051275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33243754141881293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.375533780942475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2990112087640737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4782264990980482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8005025658738738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16341974158359374, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2546650945114637, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2712586105570485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1143822238360597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17335717772244005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7772942992815366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7092139849652876, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5921657034136572, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.266134798956344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4628915531186035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11789796770736538, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6046468763380679, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6596929372912174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4987986685260712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7465869344835716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.748145701671334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6241136252056079, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34859423128097194, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9175294582257663, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4264936583870915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9637862226613505, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5925728152755182, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20806756362574655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4106313156050547, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6946387691349573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.122785071601922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.14260291966343, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15756982011891563, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.266134798956344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6939984950029008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.721723076857056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2299914270393042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6596929372912174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.972218545067311, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21763649582990763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.748145701671334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2626041652209973, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34859423128097194, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8126805456953848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9433520737632288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3139654689021851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.071405775857402, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2712586105570485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1143822238360597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1305761019872742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7772942992815366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8849757101734275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7789291380210799, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8425734527601109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04687923213317696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5625205089729544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2299914270393042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9500082153462455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5787960874219844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21763649582990763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2189403975607372, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2626041652209973, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2990112087640737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8847567684153859, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.356648729305566, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.41188353492108276, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0309804550817283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.45216261628385446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7567863755202815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23358472392245244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8180048379041305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7092139849652876, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7055647529124476, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4437725135177706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1082917497412477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4947539488912835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9860653865296232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9913625455954242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2456744178630603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14517725973572432, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25424335397335424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5518807820343001, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8120374825206906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.034128935566591134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6416134573743436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.34586381496247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.021116195805676252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06169365775128503, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9250602570109587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.2603716778671092, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6850136772877343, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4437725135177706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4009094003319382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.37941004355650454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9860653865296232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9913625455954242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2456744178630603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14517725973572432, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25424335397335424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5518807820343001, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.126092454132837, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.034128935566591134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4047190550914515, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2581220215622264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.34586381496247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0620726564226088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9816138324591818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5915502832984783, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3186425263552364, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6850136772877343, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4437725135177706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9826089431461451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2883019712887551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4865166199898985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5638518465517357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3662910978101805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.216116436179586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6011564607964153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10653351903968117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.411859994658717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9664045534165524, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6425186428713526, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.019432084616902934, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2762024554267046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.34586381496247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6744124659034668, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.130762668953631, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1948172325519657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4248108717137424, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6850136772877343, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7186091596415556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1082917497412477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6107061023096676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36471633782037904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47620267321690113, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9913625455954242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2456744178630603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3624551261630879, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.023846936145916348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1921194487272153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9664045534165524, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.034128935566591134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.019432084616902934, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6416134573743436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5542602408501713, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11491613501540421, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.191677771144938, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9250602570109587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.792727137136531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9235462430754795, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.416382902269334, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1082917497412477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4947539488912835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6944806744309272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9913625455954242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2456744178630603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14517725973572432, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25424335397335424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27707303407943407, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3034662568301476, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.034128935566591134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6416134573743436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.34586381496247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24818984207882347, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06169365775128503, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9250602570109587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.2603716778671092, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6850136772877343, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.334307083256114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1082917497412477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4858150640940084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4947539488912835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9860653865296232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9913625455954242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5659965933674833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6011564607964153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10653351903968117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5518807820343001, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9664045534165524, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.034128935566591134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6416134573743436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.34586381496247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8086630875870046, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4113311238446138, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9250602570109587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.510903294812595, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9235462430754795, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.021242878803238, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.241218904091109, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6107061023096676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0136012685581137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9860653865296232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3662910978101805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5659965933674833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6011564607964153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10653351903968117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1921194487272153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.980406605100116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2811259249429773, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.019432084616902934, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2762024554267046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3821894681718558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8086630875870046, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.659954946108104, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1948172325519657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.792727137136531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9235462430754795, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.215071348226138, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6697059050729954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1844046719392134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5699636121309632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.208886217508376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2456744178630603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6011564607964153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25424335397335424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1921194487272153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8120374825206906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6425186428713526, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2762024554267046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3821894681718558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.021116195805676252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06169365775128503, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1948172325519657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.792727137136531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9235462430754795, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.021242878803238, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5346212884642878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6107061023096676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0136012685581137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3328200820519367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3662910978101805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5659965933674833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6011564607964153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10653351903968117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1921194487272153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4052081993022991, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6425186428713526, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.019432084616902934, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.970817983439768, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.054555027319972416, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8086630875870046, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.659954946108104, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1948172325519657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.792727137136531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9235462430754795, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6443420148210708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1082917497412477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0078767549380938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9860653865296232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9913625455954242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2456744178630603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14517725973572432, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25424335397335424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29584283625443053, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9664045534165524, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.034128935566591134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21777830461989145, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2762024554267046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3821894681718558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.021116195805676252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.659954946108104, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3777326120851717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.792727137136531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9235462430754795, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4437725135177706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5782441782284828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4947539488912835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9860653865296232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8358964754665015, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2456744178630603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6317781345422282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7804552339636135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5518807820343001, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.992327589280256, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.26160687097301316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8404827036883911, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8866733269310595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.34586381496247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.021116195805676252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06169365775128503, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9250602570109587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.2603716778671092, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.22980247781119, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4437725135177706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1082917497412477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4947539488912835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3650149104027565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9913625455954242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2456744178630603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14517725973572432, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7836479783052208, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5518807820343001, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8120374825206906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.034128935566591134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47321547932429814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.03999733837966002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.34586381496247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.013030892379256, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06169365775128503, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9250602570109587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.2603716778671092, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6850136772877343, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.021242878803238, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6697059050729954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6107061023096676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4212155303563963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9860653865296232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.488580104365257, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5659965933674833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7300679523284789, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10653351903968117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1921194487272153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9664045534165524, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5112471586390362, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37319107603535995, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2762024554267046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3821894681718558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3740118153886284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.659954946108104, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1948172325519657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.792727137136531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9235462430754795, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5379859343810609, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5755691752604882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.487634183203905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3689844142387644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4684608103666848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.080210718488831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3186817532152747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08323575781379605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8573237642816645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9552014545422485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08853333392955098, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.029533830868478272, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6743602922027483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2767739797933231, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3205036474030887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3278719696199417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8281588869441828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6898288356150435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8610374556781522, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6552595401824175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16795173428585142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7678090097328769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12716571529091292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8168084623004275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.080210718488831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0724038593552519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026772240282552734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.006779802993818251, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8375457406120885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19586112092220254, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.029533830868478272, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9150554413281804, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6743602922027483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8656776034430641, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3253058747566393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5806366676937849, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8281588869441828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6610514382562952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6652303094450852, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5379859343810609, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5755691752604882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.487634183203905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3689844142387644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4684608103666848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0622021545298042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3186817532152747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08323575781379605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8573237642816645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9552014545422485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7906481345635306, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3663231043927084, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6743602922027483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2767739797933231, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3205036474030887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3278719696199417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8281588869441828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6898288356150435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8610374556781522, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10954013012131242, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5755691752604882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.487634183203905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8897854483939154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9734693449226646, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.080210718488831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.397953304827269, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08323575781379605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0809738046434925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9552014545422485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08853333392955098, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.029533830868478272, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6675114254362152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4663946141298412, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2767739797933231, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3205036474030887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3278719696199417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8281588869441828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6898288356150435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30099928099557594, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9995376617893623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1385063107556481, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.849436634637047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3689844142387644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8168084623004275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.080210718488831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0724038593552519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12684326092806372, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.040455531003798006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6635331927051433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19586112092220254, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2681674138999012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6743602922027483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2767739797933231, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5443543771740922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.902628996590526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8281588869441828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6610514382562952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4197338801994953, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3083901789248398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16795173428585142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.849436634637047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3689844142387644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8168084623004275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4321010579994922, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0048157414298939105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11657485195750152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0895826565412152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8375457406120885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19586112092220254, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.029533830868478272, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0222953840200706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6743602922027483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8494991050437932, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3253058747566393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40170461950685626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8281588869441828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6610514382562952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2949793217826473, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5379859343810609, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4635322753642044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.487634183203905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3689844142387644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4684608103666848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4647080766604329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3186817532152747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6159681907438828, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8573237642816645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9552014545422485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08853333392955098, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5623734739787294, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8460709298024017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3733282136487426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1808064795440274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3205036474030887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3278719696199417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8281588869441828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6898288356150435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6822100739926322, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5379859343810609, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.057859985712458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.098949704946551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3689844142387644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6303966045224737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.080210718488831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2500787513654692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08323575781379605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8573237642816645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7336026561884752, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08853333392955098, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.029533830868478272, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2148241921557807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.32404310197614206, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3205036474030887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10076326602955532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8281588869441828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11146915078634201, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8610374556781522, enabled: true}
  - id: 10035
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6935156461003795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6551617570759619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.849436634637047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3689844142387644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8168084623004275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6824918685645301, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0724038593552519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026772240282552734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25424335397335424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.032673358300316, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19586112092220254, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9074615373957811, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4392321796086076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2767739797933231, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6641237594016818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40170461950685626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8281588869441828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6610514382562952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4197338801994953, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24355920783606877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7173682588139862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.487634183203905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3689844142387644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4684608103666848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.080210718488831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.956509227841984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08323575781379605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8573237642816645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9552014545422485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08853333392955098, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.026444006788032486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12190430055266765, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6743602922027483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2767739797933231, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3205036474030887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3278719696199417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8281588869441828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6898288356150435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0111499195146083, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9995376617893623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16795173428585142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.849436634637047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3689844142387644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.050263939455035045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.243101662624727, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0724038593552519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026772240282552734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25424335397335424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8375457406120885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19586112092220254, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5368497790073414, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43636334313304004, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23544208341094475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2767739797933231, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3253058747566393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03709350391293981, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8281588869441828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6610514382562952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4197338801994953, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9995376617893623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7423429803636883, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1376752880598222, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.28129632303137875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8168084623004275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.080210718488831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0724038593552519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026772240282552734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8573237642816645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19640156607701642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3985473988032127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.029533830868478272, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6743602922027483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2767739797933231, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3253058747566393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9656156757523027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46582670091964706, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6610514382562952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.927508770641829, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9995376617893623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.139124064090021, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3729696716142519, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3689844142387644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0710351347624507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.080210718488831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0724038593552519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08323575781379605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8573237642816645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8375457406120885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19586112092220254, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7109343361089634, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8796825523831331, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5429127098173926, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2767739797933231, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3253058747566393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24567758227548475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3020184825674176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6610514382562952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.38495090787337394, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9995376617893623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3850569264460806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43240318262511407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3689844142387644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8168084623004275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.080210718488831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0724038593552519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026772240282552734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25424335397335424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8375457406120885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19586112092220254, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.029533830868478272, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6743602922027483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17836327460621937, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3253058747566393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40170461950685626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8281588869441828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6610514382562952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5138628448387575, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5379859343810609, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8904876154815013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.487634183203905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3689844142387644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8712671516249533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.080210718488831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3186817532152747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08323575781379605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8573237642816645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9552014545422485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08853333392955098, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.029533830868478272, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7175993804612023, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.05588785376696659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3205036474030887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4828205608408803, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8281588869441828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6898288356150435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8610374556781522, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44539731819873485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1334231754744866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24810271882937962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37062293905331467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0014638163687848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1321617048867578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.65179053614774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24281143511032766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3756516119851305, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16091951182717196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22754603281713326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.681826646511584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.364267515247942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5409933911934964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3488552848137803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9762561678839861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.309282176985274, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.420558697329263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1334231754744866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.877084625564494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.65816665608575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1117254266132246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7418210791727449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.65179053614774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9814175868811301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.020229821081395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.018681152512792287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22754603281713326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6063376531469191, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.681826646511584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.6320272079606495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20363743571613074, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19642455498305922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.027386762234894446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7259108603222373, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0526577316568844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.403049091936005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8391861172375523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.65816665608575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.592464454457221, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7418210791727449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8624294148072595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7770777425938954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5051317184505792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16091951182717196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22754603281713326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.726361287361769, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5612997385539682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.6320272079606495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4621265355635864, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19642455498305922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.027386762234894446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9681060458567154, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5332106985797422, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1334231754744866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8387942406947577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6738371539413561, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7683108891782573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5840155469443217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4210997547016215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6607769532828717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8431192888754506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03601697566325955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22754603281713326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09627461567866002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.060435446694766, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.681826646511584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.7513967486794497, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18929741213164267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0802300639311666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2687869133143304, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.623899824784834, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19028694069437457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1334231754744866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8387942406947577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37062293905331467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0014638163687848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6563837458963546, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4210997547016215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7770777425938954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2707403996209132, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16091951182717196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22754603281713326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.681826646511584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.285797909618744, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9414328697813916, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.861165664592848, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2687869133143304, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3712793042084965, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5332106985797422, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1334231754744866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8387942406947577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6738371539413561, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.219458825676382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5840155469443217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2460181432832356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7770777425938954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9406001041703682, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.00033865843755694763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19139824147438636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09627461567866002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2142715211764328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.681826646511584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.410104262702065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18929741213164267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0802300639311666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1198649743806948, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3712793042084965, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.420558697329263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1334231754744866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.877084625564494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.65816665608575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7683108891782573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7418210791727449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.65179053614774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7770777425938954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44202695956381133, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16091951182717196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22754603281713326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.293595135392317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.681826646511584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.6320272079606495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7049726646748368, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5047244031631661, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.027386762234894446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7259108603222373, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5332106985797422, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1334231754744866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.877084625564494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6037707303830846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7683108891782573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0746507263281542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0979020179720143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18256892554399068, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7770777425938954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5232225835897854, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03601697566325955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22754603281713326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3268424342513591, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.681826646511584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.6320272079606495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18929741213164267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8212909623915902, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2687869133143304, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7259108603222373, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5332106985797422, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1334231754744866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5479423602515484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6738371539413561, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7683108891782573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5840155469443217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4210997547016215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7022038440735086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2707403996209132, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03601697566325955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0411523284340718, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09627461567866002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.060435446694766, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.681826646511584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.769451830319834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22958137554405036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0802300639311666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2687869133143304, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.854589462291244, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.14915695524384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1334231754744866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8387942406947577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.91037152955161, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7683108891782573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7418210791727449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9200547856190417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7770777425938954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7887286171437419, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03601697566325955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22754603281713326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.681826646511584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.6320272079606495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.44083884573332455, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19642455498305922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2687869133143304, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5967095888054526, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.420558697329263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1334231754744866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24810271882937962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37062293905331467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7683108891782573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7418210791727449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.65179053614774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0082895936340488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.020229821081395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9064876635779273, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22754603281713326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.681826646511584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.364267515247942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5409933911934964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19642455498305922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.027386762234894446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7259108603222373, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.420558697329263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1334231754744866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.877084625564494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9766603169847093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7568203151401938, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7418210791727449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.65179053614774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7770777425938954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.020229821081395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16091951182717196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22754603281713326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5538428950910506, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.6320272079606495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8380475224547923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36327953491556586, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.027386762234894446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7259108603222373, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7027170350029084, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1334231754744866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24810271882937962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6738371539413561, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0014638163687848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5840155469443217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1737044282730171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24281143511032766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3756516119851305, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03601697566325955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22754603281713326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.681826646511584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.364267515247942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5409933911934964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3488552848137803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9762561678839861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.309282176985274, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44539731819873485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1334231754744866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24810271882937962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6738371539413561, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9991470936164222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3978895666859869, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.65179053614774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24281143511032766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3756516119851305, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03601697566325955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22754603281713326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.060435446694766, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.681826646511584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.769451830319834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18929741213164267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0802300639311666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9762561678839861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.205610977952759, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5332106985797422, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1334231754744866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8387942406947577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9351616026893952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9001265192121566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4432634990601125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5717982776393364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2089594035472078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5538931613288258, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03601697566325955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5165918175438406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09627461567866002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.681826646511584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.101606457437921, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4621265355635864, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8196921820761418, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.027386762234894446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3712793042084965, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9415721070751966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2638731626867452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.877084625564494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.65816665608575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7683108891782573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.43657872417281185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.65179053614774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7770777425938954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2707403996209132, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16091951182717196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22754603281713326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09627461567866002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.060435446694766, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.681826646511584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.769451830319834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4621265355635864, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19642455498305922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2687869133143304, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7259108603222373, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44539731819873485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7961598133202799, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24810271882937962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12512473438103822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0158564640342602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1321617048867578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.65179053614774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24281143511032766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40830117374458946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43509143764734187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22754603281713326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.009791724327875784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.238225013391263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03606573284670023, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3488552848137803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9762561678839861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.309282176985274, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.420558697329263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8902481521314349, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.877084625564494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.65816665608575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7683108891782573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09693465194505113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.65179053614774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7770777425938954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9870142413724019, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9535558500078936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22754603281713326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.681826646511584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.6320272079606495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4621265355635864, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19642455498305922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.027386762234894446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7259108603222373, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20115044688253772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1334231754744866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24810271882937962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19325174217860064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0014638163687848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7418210791727449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.05667931822495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3978643735325902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7770777425938954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3756516119851305, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16091951182717196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22754603281713326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4580370966911054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.90878271573441, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5409933911934964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41133365174799963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9762561678839861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.309282176985274, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4244343829701252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1334231754744866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8387942406947577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6738371539413561, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7683108891782573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5840155469443217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.65179053614774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24281143511032766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0946531090999925, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03601697566325955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22754603281713326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09627461567866002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.772271669461067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.681826646511584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.364267515247942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6906605817985432, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0802300639311666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9762561678839861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.309282176985274, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44539731819873485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1334231754744866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38877531202565696, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37062293905331467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1421695158502687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9353824725421767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.65179053614774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24281143511032766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5865003077376787, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16091951182717196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22754603281713326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.969940933859886, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.681826646511584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.364267515247942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5409933911934964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3488552848137803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9762561678839861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.772285450176152, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5332106985797422, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1334231754744866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8387942406947577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5364508008392711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9967563291125878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1321617048867578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.288477938868187, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24281143511032766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3756516119851305, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16091951182717196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22754603281713326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.060435446694766, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4341905558581688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.364267515247942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5409933911934964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0802300639311666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2687869133143304, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3712793042084965, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5539799711470501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7532511781547355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4329783474055557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8977654088899067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6320039214687043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4237310260007716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22594417516653778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5991507948494049, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6440356274607137, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8120374825206906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.034128935566591134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16683943877052415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4357197561018005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.021116195805676252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5782883645055356, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4789952265558526, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.970425164254148, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7877105550763599, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7854850689182834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5269046675923117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4947539488912835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9705780141411976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.729109797799464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3796155678104374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14517725973572432, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5777611997147242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7366933057687046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7710090362659945, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6672157142392529, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.37307253578179517, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0935076813514613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13519150117638726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07864563055321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6584754697740229, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.970425164254148, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4882884655611162, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5539799711470501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7532511781547355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4329783474055557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9705780141411976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45304951683494643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4237310260007716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22594417516653778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2912189237701283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7366933057687046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.756386260198502, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.034128935566591134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.22747257610324167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.5121910402816465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.021116195805676252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5782883645055356, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4789952265558526, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.970425164254148, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7877105550763599, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5539799711470501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7532511781547355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4329783474055557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9705780141411976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10387789484025028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4237310260007716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22594417516653778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4799188177093567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7593739254385556, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.756386260198502, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.034128935566591134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1430446746993805, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.187082143800424, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4357197561018005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.021116195805676252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7217531180192387, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4789952265558526, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.970425164254148, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7877105550763599, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5539799711470501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7532511781547355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4329783474055557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1338243784937805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6320039214687043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.006541701649183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4008622908854813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3001817212955351, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6440356274607137, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8120374825206906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.034128935566591134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16683943877052415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4357197561018005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.021116195805676252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5782883645055356, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4789952265558526, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.970425164254148, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7877105550763599, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4461096485761139, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7532511781547355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9513193620284115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4329783474055557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8977654088899067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6320039214687043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4237310260007716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22594417516653778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12115379496138348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6440356274607137, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.756386260198502, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.034128935566591134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5806066273595755, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16683943877052415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4357197561018005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.021116195805676252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5782883645055356, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.140806775324286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.9176023724244406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7877105550763599, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5539799711470501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.765803228383842, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2523339132769475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4329783474055557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0437835912932825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5788945532966371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9412841062616026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22594417516653778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2927340708086704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5892905063000043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.62501905607075, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.034128935566591134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16683943877052415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4357197561018005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6182636672056698, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07864563055321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.140806775324286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.74743091635158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6046852005559233, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5539799711470501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7532511781547355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16482424118686506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.186431878890156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6320039214687043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9412841062616026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22594417516653778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2927340708086704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7366933057687046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.756386260198502, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.034128935566591134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16683943877052415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4357197561018005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.021116195805676252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07864563055321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.140806775324286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.3125823246573805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7877105550763599, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4437725135177706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0029509409378394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5911184167177841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.53700986536652, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9913625455954242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2456744178630603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7157454029423911, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4013357467641179, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.760766419874762, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8120374825206906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.034128935566591134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6416134573743436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.162643809033005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26244412987960625, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16171801920908274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1562491757524207, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5870742670586597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6850136772877343, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5021262199181298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4455212691083195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4947539488912835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6263411111758463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9913625455954242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2456744178630603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8767976544016589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4013357467641179, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5518807820343001, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.503300767256581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.034128935566591134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03420226544363969, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.162908098862749, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5160660803225059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9722853558029783, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9250602570109587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23310329897321885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0072227853569022, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4437725135177706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0029509409378394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6703160093478497, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.518547476144907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9639132030716575, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9492009857702512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5162346650843137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4013357467641179, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5518807820343001, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.644229992534807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5310894947635019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16158601423638896, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7780744335176648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.162643809033005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9665896315313681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.295011621447793, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9250602570109587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5870742670586597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6850136772877343, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4437725135177706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0541618932157846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5911184167177841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6263411111758463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9913625455954242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2456744178630603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7933220315353278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4013357467641179, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17981243933265856, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8120374825206906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5456397306776578, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6416134573743436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.162643809033005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5160660803225059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11909486226246216, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1663779856331726, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23310329897321885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6850136772877343, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4437725135177706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1043592271193687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2775227042699382, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.045018561107343924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.53700986536652, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9913625455954242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7556848279789283, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05202562750002554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4013357467641179, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3423438813026793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8120374825206906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.034128935566591134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6416134573743436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.162908098862749, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26244412987960625, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16171801920908274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1562491757524207, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6467550911166133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0072227853569022, enabled: true}
  - id: 10077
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2536246434417402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0029509409378394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4947539488912835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6263411111758463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7932291279533876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2091231748357254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14517725973572432, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39610865179630805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1172646081349686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8120374825206906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.45093451402269535, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16158601423638896, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6416134573743436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7846382599120043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5232385027440516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16171801920908274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1686557191932077, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5870742670586597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6850136772877343, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4437725135177706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0029509409378394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47767223213292864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4814353238680495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5704554007275349, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2456744178630603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7157454029423911, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8615354738587997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.481743268455682, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.1216956001308005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.034128935566591134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16158601423638896, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6416134573743436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.162908098862749, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26244412987960625, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16171801920908274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9250602570109587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4746023952465719, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36239924550193126, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4437725135177706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.431653515696583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5911184167177841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.53700986536652, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9913625455954242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5894201049754606, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3991357815031034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4105400573691842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.760766419874762, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8120374825206906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1100753224797005, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6416134573743436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.577067296460215, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5160660803225059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16171801920908274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9250602570109587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5870742670586597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0072227853569022, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5021262199181298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4455212691083195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4947539488912835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6263411111758463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9913625455954242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4086954713550117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14517725973572432, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4013357467641179, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5518807820343001, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8120374825206906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.034128935566591134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6416134573743436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4443338624427944, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5160660803225059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8158864202455041, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9250602570109587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2100720450010792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0072227853569022, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9735106526249042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3227175523565529, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4947539488912835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7807923131353012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.543196442633912, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2456744178630603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7157454029423911, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4013357467641179, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5518807820343001, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8120374825206906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3584272677017017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8254180695199855, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.752964023682325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5160660803225059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08170896205932429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1562491757524207, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5870742670586597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6850136772877343, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9257847713545253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23231421053516954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7411048808689912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8630027365515522, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37590153385857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.7549276898996076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6496671664737006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11704910102634747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6197493035873196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8704943831424363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2972577453839995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2415636924025673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27471955414776533, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7828284162589798, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.162908098862749, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829146287454809, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.659954946108104, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3614974349781053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.435461224971502, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45830714706066566, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6985338081963826, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23231421053516954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5443768165547946, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46315380100521586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7304292630319744, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2010523066310257, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.442442519658811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11704910102634747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6197493035873196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8704943831424363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1998885043713114, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38427931095622264, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27471955414776533, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7828284162589798, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6947565244698501, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1461926253254378, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.659954946108104, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.626070003579076, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.435461224971502, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3330098866926081, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1239932314084333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23231421053516954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09518674241834968, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8630027365515522, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7304292630319744, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2010523066310257, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.442442519658811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11704910102634747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6197493035873196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5569032832814744, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7531987963238798, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5901835062810626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.30885524922032076, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7828284162589798, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1134480936963174, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4833137902876178, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1144051595181421, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9070660874011885, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.435461224971502, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3330098866926081, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6985338081963826, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08764871906365679, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5443768165547946, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8630027365515522, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7304292630319744, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2010523066310257, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.442442519658811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11704910102634747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.51768387008319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8704943831424363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7531987963238798, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38427931095622264, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.28126173455049736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6070268462697572, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.162908098862749, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829146287454809, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.659954946108104, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9070660874011885, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.435461224971502, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3330098866926081, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.346354949794413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23231421053516954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5443768165547946, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8630027365515522, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7304292630319744, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2010523066310257, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.442442519658811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11704910102634747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6197493035873196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8704943831424363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31670230313994135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38427931095622264, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27471955414776533, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.32905023718511256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.162908098862749, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829146287454809, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.826348925682754, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9070660874011885, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.435461224971502, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3330098866926081, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6985338081963826, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7737936558722909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8528316058386864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8630027365515522, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.221691198878248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2010523066310257, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9114448511235964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11704910102634747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6197493035873196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8704943831424363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1465704380918842, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38427931095622264, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27471955414776533, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7828284162589798, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.197402764612471, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.04289253945538185, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.659954946108104, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9070660874011885, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.435461224971502, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1913059459678963, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44539731819873485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4585814815147128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2609368110458543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.01316434123041521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0014638163687848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6941812357382671, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3489141676459868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24281143511032766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7165645772470197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16091951182717196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10652720880573482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0122246155973436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5852409128978084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12287696845877527, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27317926021920647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10592285363580833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.00594122819986233, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44539731819873485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18239916825669122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2609368110458543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.01316434123041521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0014638163687848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6941812357382671, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3489141676459868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24281143511032766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49976365486514274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21359685092700093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.804170139438702, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0122246155973436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5852409128978084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5409933911934964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.981390744716473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10592285363580833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32293672908119486, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37154617615187013, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4585814815147128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7580304713079232, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6631816233137026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0014638163687848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6941812357382671, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3489141676459868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16114615246349556, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24281143511032766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7165645772470197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16091951182717196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10652720880573482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0122246155973436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5852409128978084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5409933911934964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.981390744716473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10592285363580833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.01195535642167056, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5302529312228597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9605574612295967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2805049566817817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.01316434123041521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0014638163687848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6941812357382671, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3489141676459868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22996360224710363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3714222846164157, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16091951182717196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10652720880573482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27091107726470887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0122246155973436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5852409128978084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2914503721828032, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0999490838561619, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10592285363580833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3079951153842644, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44539731819873485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2194597058192861, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2609368110458543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.01316434123041521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0014638163687848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6941812357382671, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3489141676459868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5027312909974433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7165645772470197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4367023638822935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2803276764915548, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0122246155973436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5852409128978084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5409933911934964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.981390744716473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10592285363580833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.01195535642167056, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44539731819873485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6114795792978197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0974517989848867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.01316434123041521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5495131258964554, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5096244724742536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3489141676459868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4166701270119166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2484350610235841, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20412629890419282, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10652720880573482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0122246155973436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5852409128978084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5409933911934964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.981390744716473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0971252833945813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.01195535642167056, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44539731819873485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4585814815147128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2609368110458543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07523592440101706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0014638163687848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6941812357382671, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3489141676459868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24281143511032766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7165645772470197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16091951182717196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10652720880573482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5460307097395873, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1885600083929204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0122246155973436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2514813857100987, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5409933911934964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9828349184062923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10592285363580833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07463842915853106, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44539731819873485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4585814815147128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2609368110458543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04751790735763403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5481860863312102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6941812357382671, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3489141676459868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24281143511032766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7165645772470197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16091951182717196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5042584128942709, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0122246155973436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5852409128978084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5409933911934964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5765938101940289, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10592285363580833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.01195535642167056, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19602289943188655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5184698061333932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1762381099133368, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.614799595499939, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0014638163687848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2832729352812379, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3489141676459868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33895080889923224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24281143511032766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7165645772470197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16091951182717196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10652720880573482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4281483119346405, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0770829685893317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.048817469218746634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5852409128978084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5409933911934964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.981390744716473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14134962611437205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.01195535642167056, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44539731819873485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19604790217518958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2609368110458543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.01316434123041521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31271162589266555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6941812357382671, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3489141676459868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09854825759654423, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7165645772470197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16091951182717196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40130280914432026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.739056561593729, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1471411262941007, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.681999867418699, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5409933911934964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.981390744716473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10592285363580833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.01195535642167056, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44539731819873485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27991240339563095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5525691287619865, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.01316434123041521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5987857578145026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14264387277676716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.077363405990863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24281143511032766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7165645772470197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16091951182717196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10652720880573482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0122246155973436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3370132360187674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5409933911934964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.981390744716473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10592285363580833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.01195535642167056, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44539731819873485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3558328748202402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2609368110458543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.01316434123041521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0014638163687848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6941812357382671, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3489141676459868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20674094579250135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7165645772470197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0258640894419375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10652720880573482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0122246155973436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.43793374340774127, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16892726469745284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.025952045684580205, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7501620601752241, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.01195535642167056, enabled: true}
species:
  - id: 86
    best_fitness: 2.8240672375572378
    last_improved: 72
    created: 59
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10010, 10012, 10013]
    representative:
      id: 9974
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6860870961481724, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.02538272198138486, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.324904314836164, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.2299914270393042, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9500082153462455, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3812139397490958, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.21763649582990763, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2189403975607372, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.9104038426349388, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2990112087640737, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.42030356722074125, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8005025658738738, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.3685465909505787, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.071405775857402, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.2712586105570485, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.600353789062503, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.058823414021957524, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7772942992815366, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7092139849652876, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.5921657034136572, enabled: true}
  - id: 105
    best_fitness: 1.6898265817498626
    last_improved: 83
    created: 82
    members: [10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063]
    representative:
      id: 9949
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5332106985797422, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.2630138365915263, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8387942406947577, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4694206042241275, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.62239452393313, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5840155469443217, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.65179053614774, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6096675354262453, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.24281143511032766, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.2707403996209132, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.09220353943955456, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.22754603281713326, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.245535574292766, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.925982548143723, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6453533033599188, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.6320272079606495, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.18929741213164267, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.0802300639311666, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2687869133143304, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4369950281187762, enabled: true}
  - id: 114
    best_fitness: 1.6898265817498626
    last_improved: 90
    created: 88
    members: [10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10023, 10024, 10025, 10026, 10064, 10065, 10066, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10086]
    representative:
      id: 9920
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.4437725135177706, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.1082917497412477, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4947539488912835, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9860653865296232, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.9913625455954242, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.2456744178630603, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.14517725973572432, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.25424335397335424, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5518807820343001, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.8120374825206906, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.034128935566591134, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6416134573743436, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.34586381496247, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.021116195805676252, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.06169365775128503, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9250602570109587, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -3.2603716778671092, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6850136772877343, enabled: true}
  - id: 119
    best_fitness: 1.6898265817498626
    last_improved: 99
    created: 96
    members: [10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041]
    representative:
      id: 9936
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.2830769663847754, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5755691752604882, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.849436634637047, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3689844142387644, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.4684608103666848, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.4360869603907238, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.3186817532152747, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.37200531110121626, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.36300835985806584, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9552014545422485, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.798542760624123, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.029533830868478272, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6067238139500227, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6743602922027483, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2767739797933231, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8509282359644968, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7897043504018857, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8281588869441828, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9521817876181291, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4197338801994953, enabled: true}
  - id: 120
    best_fitness: 1.6898265817498626
    last_improved: 96
    created: 96
    members: [10088, 10090, 10092, 10093, 10095, 10099]
    representative:
      id: 9961
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.44539731819873485, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1334231754744866, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5739233302028987, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5801611403131764, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.6734734704502858, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6941812357382671, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.65179053614774, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.666900218351324, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7165645772470197, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.3006989404815559, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.22754603281713326, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.159226780033866, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.681826646511584, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.6320272079606495, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.4652141102877668, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.25743969973818936, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9762561678839861, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.309282176985274, enabled: true}
  - id: 128
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10084]
    representative:
      id: 9922
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.471065371762168, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8586308951213119, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6821521391093581, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5062045825919438, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7263523486295317, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.5953233504111815, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4564299279588869, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.11704910102634747, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5146727356492617, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.3047634121550646, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 4.026228470360637, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.034128935566591134, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.27471955414776533, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6274939060112658, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.162908098862749, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9031399934633546, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.06169365775128503, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0289048771761817, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -3.792727137136531, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9601705564207244, enabled: true}
  - id: 129
    best_fitness: 0.516580539947325
    last_improved: 99
    created: 99
    members: [10082, 10083, 10085, 10087]
    representative:
      id: 9926
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.6985338081963826, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.23231421053516954, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.5443768165547946, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8630027365515522, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7304292630319744, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.2010523066310257, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.442442519658811, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.11704910102634747, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6197493035873196, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.8704943831424363, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7531987963238798, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.38427931095622264, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.27471955414776533, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7828284162589798, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.162908098862749, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7829146287454809, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.659954946108104, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9070660874011885, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -4.435461224971502, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.3330098866926081, enabled: true}
  - id: 130
    best_fitness: 0.549562441704524
    last_improved: 99
    created: 99
    members: [10089, 10091, 10094, 10096, 10097, 10098]
    representative:
      id: 9945
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.44539731819873485, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4585814815147128, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2609368110458543, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.01316434123041521, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.0014638163687848, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6941812357382671, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3489141676459868, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.16464096782635074, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.24281143511032766, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7165645772470197, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.16091951182717196, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.10652720880573482, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.0932177331581028, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.0611156626327864, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.0122246155973436, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5852409128978084, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5409933911934964, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.981390744716473, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.10592285363580833, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.01195535642167056, enabled: true}
  - id: 131
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10009, 10011]
    representative:
      id: 10009
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.266134798956344, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9731369441425414, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6137156829989044, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.342952730003366, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6596929372912174, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.5787960874219844, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7465869344835716, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.5159770258068679, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2989534061699062, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.34859423128097194, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.42030356722074125, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4264936583870915, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.34749233345720576, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.1182345665908313, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2609075521713239, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5639153991443209, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.794888979210046, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.122785071601922, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.14260291966343, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4348647578815982, enabled: true}
  - id: 132
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10022]
    representative:
      id: 10022
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.021242878803238, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.5346212884642878, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.6107061023096676, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0136012685581137, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.3328200820519367, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.3662910978101805, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.5659965933674833, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6011564607964153, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.10653351903968117, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.1921194487272153, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.4052081993022991, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6425186428713526, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.019432084616902934, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.970817983439768, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.054555027319972416, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8086630875870046, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.659954946108104, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.1948172325519657, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -3.792727137136531, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9235462430754795, enabled: true}
  - id: 133
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10067, 10068, 10069]
    representative:
      id: 10067
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5539799711470501, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.7532511781547355, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2106259371553096, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4329783474055557, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9705780141411976, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.10387789484025028, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4237310260007716, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.22594417516653778, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4799188177093567, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7593739254385556, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 3.756386260198502, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.034128935566591134, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.1430446746993805, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.187082143800424, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.4357197561018005, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.021116195805676252, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7217531180192387, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.4789952265558526, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -3.970425164254148, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7877105550763599, enabled: true}
champion:
  fitness: 2.8240672375572378
  generation: 20
  genome:
    id: 2031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.266134798956344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4628915531186035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137156829989044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6046468763380679, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6596929372912174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4987986685260712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.162467433599497, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46658606750652, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2626041652209973, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34859423128097194, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42030356722074125, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4264936583870915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5757592817321457, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8375938509703222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8203907303303899, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0999102540923338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6489215180387375, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.122785071601922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8849757101734275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5097113680804974, enabled: true}
history:
  - [0, 0.5043956505371427, 0.009466712437780602, 0.0664124090979562, 0, 76, 3, 6, 20, 0]
  - [1, 0.7265398309286197, 0.03051463408969993, 0.13419027974551076, 0, 105, 6, 6, 20, 0]
  - [2, 1.6898265817498626, 0.19236642737644513, 0.35748072362537303, 0, 209, 5, 6, 20, 0]
  - [3, 1.6898265817498626, 0.29622370576154766, 0.3599821884999035, 0, 300, 5, 6, 20.01, 0.01]
  - [4, 1.6898265817498626, 0.29825374864623044, 0.4501520113139896, 0, 400, 6, 6, 20, 0]
  - [5, 1.6898265817498626, 0.5294774132280483, 0.5586919831500526, 0, 500, 4, 6, 20, 0]
  - [6, 1.6898265817498626, 0.5492608922817419, 0.48939959260442034, 0, 600, 5, 6, 20, 0]
  - [7, 1.6898265817498626, 0.5286180919763341, 0.5793561612825806, 0, 700, 6, 6, 20, 0]
  - [8, 1.6898265817498626, 0.5116824606540017, 0.547730220302924, 0, 800, 4, 6, 20, 0]
  - [9, 1.6898265817498626, 0.6723363193119424, 0.6268833720767496, 0, 900, 6, 6, 20, 0]
  - [10, 1.6898265817498626, 0.5726128570979023, 0.5920387828658589, 0, 1000, 5, 6, 20.01, 0.01]
  - [11, 1.6898265817498626, 0.6070658878113122, 0.5653100184142704, 0, 1100, 5, 6, 20, 0]
  - [12, 1.6898265817498626, 0.555721359689781, 0.5464720290767162, 0, 1200, 6, 6, 20, 0]
  - [13, 1.6898265817498626, 0.7204910737749459, 0.6235555175398381, 0, 1300, 6, 6, 20, 0]
  - [14, 1.6898265817498626, 0.6100752742134554, 0.5868116310323166, 0, 1400, 7, 6, 20, 0]
  - [15, 1.6898265817498626, 0.6162711466209148, 0.5936558640247744, 0, 1500, 6, 6, 20, 0]
  - [16, 1.6898265817498626, 0.767949985831693, 0.6728940520053974, 0, 1600, 9, 6, 20, 0]
  - [17, 1.6898265817498626, 0.7441645801980958, 0.6341427535589602, 0, 1700, 9, 6, 20, 0]
  - [18, 1.6898265817498626, 0.6482809433940122, 0.6501739488851342, 0, 1800, 8, 6, 20, 0]
  - [19, 1.6898265817498626, 0.7770577631982397, 0.5725439227986925, 0, 1900, 11, 6, 20, 0]
  - [20, 2.8240672375572378, 0.792596833042747, 0.6651238285953534, 0, 2031, 11, 6, 20, 0]
  - [21, 2.8240672375572378, 0.772880231821669, 0.6554758829474921, 0, 2100, 10, 6, 20.02, 0.02]
  - [22, 2.8240672375572378, 0.6906974955341478, 0.5941409750516209, 0, 2200, 10, 6, 20, 0]
  - [23, 2.8240672375572378, 0.8107884955079183, 0.63263023289244, 0, 2300, 7, 6, 20, 0]
  - [24, 2.8240672375572378, 0.811411191543917, 0.6811677526667961, 0, 2400, 7, 6, 20, 0]
  - [25, 2.8240672375572378, 0.8214914053881757, 0.669990380501152, 0, 2500, 6, 6, 20, 0]
  - [26, 2.8240672375572378, 0.6868509296001848, 0.639483007029245, 0, 2600, 6, 6, 20, 0]
  - [27, 2.8240672375572378, 0.5859768730277859, 0.5975655872906013, 0, 2700, 3, 6, 20, 0]
  - [28, 2.8240672375572378, 0.6609736671881401, 0.6319244170078154, 0, 2800, 3, 6, 20, 0]
  - [29, 2.8240672375572378, 0.5312853964501273, 0.5670508514590161, 0, 2900, 4, 6, 20, 0]
  - [30, 2.8240672375572378, 0.52187156547048, 0.5467531859665102, 0, 3000, 6, 6, 20, 0]
  - [31, 2.8240672375572378, 0.4976118347164526, 0.41944499401203444, 0, 3100, 8, 6, 20, 0]
  - [32, 2.8240672375572378, 0.6136339294230154, 0.5587884165298247, 0, 3200, 8, 6, 20, 0]
  - [33, 2.8240672375572378, 0.7108836638889346, 0.6277658872739632, 0, 3300, 7, 6, 20, 0]
  - [34, 2.8240672375572378, 0.5722810075937804, 0.5605120424427668, 0, 3400, 6, 6, 20, 0]
  - [35, 2.8240672375572378, 0.6148358802698223, 0.5310519431785403, 0, 3500, 5, 6, 20, 0]
  - [36, 2.8240672375572378, 0.6590941686465817, 0.6000531204124464, 0, 3600, 7, 6, 20, 0]
  - [37, 2.8240672375572378, 0.6430866938922116, 0.6099338589370189, 0, 3700, 5, 6, 20, 0]
  - [38, 2.8240672375572378, 0.684797139366935, 0.6368094975732599, 0, 3800, 6, 6, 20.01, 0.01]
  - [39, 2.8240672375572378, 0.7270470314481233, 0.6533091294692449, 0, 3900, 7, 6, 20.01, 0.01]
  - [40, 2.8240672375572378, 0.7245203468789885, 0.6317514770656566, 0, 4000, 7, 6, 20, 0]
  - [41, 2.8240672375572378, 0.5866420932166077, 0.5870367095074548, 0, 4100, 10, 6, 20, 0]
  - [42, 2.8240672375572378, 0.6336856570756614, 0.6096312832260486, 0, 4200, 11, 6, 20, 0]
  - [43, 2.8240672375572378, 0.5748417670325618, 0.5907096424310426, 0, 4300, 12, 6, 20, 0]
  - [44, 2.8240672375572378, 0.5879762593932777, 0.6259178665263181, 0, 4400, 11, 6, 20, 0]
  - [45, 2.8240672375572378, 0.6327811100399419, 0.6152653032025283, 0, 4500, 13, 6, 20, 0]
  - [46, 2.8240672375572378, 0.6507408778211686, 0.5480268054541578, 0, 4600, 12, 6, 20, 0]
  - [47, 2.8240672375572378, 0.5879302878548941, 0.5718996601615121, 0, 4769, 11, 6, 20, 0]
  - [48, 2.8240672375572378, 0.6770852753696727, 0.5724343174501832, 0, 4821, 7, 6, 20, 0]
  - [49, 2.8240672375572378, 0.8091435906268161, 0.6387036418672565, 0, 4900, 6, 6, 20, 0]
  - [50, 2.8240672375572378, 0.5959865570022564, 0.5629814512706063, 0, 5000, 5, 6, 20, 0]
  - [51, 2.8240672375572378, 0.7179187716880061, 0.6730341090786633, 0, 5100, 4, 6, 20, 0]
  - [52, 2.8240672375572378, 0.6964300994486022, 0.5999464697016211, 0, 5200, 6, 6, 20, 0]
  - [53, 2.8240672375572378, 0.7019054331078827, 0.593671281977471, 0, 5300, 7, 6, 20, 0]
  - [54, 2.8240672375572378, 0.6144536976956257, 0.5366699418811186, 0, 5400, 9, 6, 20, 0]
  - [55, 2.8240672375572378, 0.6593008895832959, 0.5472451936497763, 0, 5500, 10, 6, 20, 0]
  - [56, 2.8240672375572378, 0.5759711818824892, 0.5579275391035788, 0, 5600, 10, 6, 20, 0]
  - [57, 2.8240672375572378, 0.6817786428928091, 0.5431079937459294, 0, 5700, 13, 6, 20, 0]
  - [58, 2.8240672375572378, 0.7700302013609326, 0.6144270119661214, 0, 5800, 12, 6, 20, 0]
  - [59, 2.8240672375572378, 0.6755034158342497, 0.5280487167823122, 0, 5900, 14, 6, 20.01, 0.01]
  - [60, 2.8240672375572378, 0.6028661240498723, 0.5003007385509356, 0, 6000, 14, 6, 20, 0]
  - [61, 2.8240672375572378, 0.5617806782940109, 0.45800067732195826, 0, 6100, 13, 6, 20, 0]
  - [62, 2.8240672375572378, 0.5898774671340988, 0.4851290756399403, 0, 6200, 13, 6, 20, 0]
  - [63, 2.8240672375572378, 0.554823630240376, 0.5491652528503851, 0, 6387, 10, 6, 20, 0]
  - [64, 2.8240672375572378, 0.6670704277765, 0.5735195347264291, 0, 6491, 9, 6, 20, 0]
  - [65, 2.8240672375572378, 0.7111203167181711, 0.5590588957080702, 0, 6584, 9, 6, 20, 0]
  - [66, 2.8240672375572378, 0.7075844702621497, 0.5373269326260567, 0, 6689, 9, 6, 20, 0]
  - [67, 2.8240672375572378, 0.6676140685745426, 0.5368880974229814, 0, 6786, 9, 6, 20, 0]
  - [68, 2.8240672375572378, 0.7294271298673171, 0.5767976830517669, 0, 6887, 10, 6, 20, 0]
  - [69, 2.8240672375572378, 0.6692105054158783, 0.5413888686586068, 0, 6986, 11, 6, 20.01, 0.01]
  - [70, 2.8240672375572378, 0.6476721755920173, 0.5031744395845287, 0, 7079, 12, 6, 20, 0]
  - [71, 2.8240672375572378, 0.6186089761006242, 0.509301475489147, 0, 7172, 11, 6, 20, 0]
  - [72, 2.8240672375572378, 0.6318043979352436, 0.5472868881788582, 0, 7274, 11, 6, 20, 0]
  - [73, 2.8240672375572378, 0.7386306028728309, 0.54021944005873, 0, 7355, 11, 6, 20, 0]
  - [74, 2.8240672375572378, 0.6830285425578847, 0.5444073159449528, 0, 7443, 10, 6, 20, 0]
  - [75, 2.8240672375572378, 0.7180267678592425, 0.5823599886290893, 0, 7530, 9, 6, 20, 0]
  - [76, 2.8240672375572378, 0.6418777726192018, 0.5583017382919728, 0, 7634, 10, 6, 20, 0]
  - [77, 2.8240672375572378, 0.6911902106868351, 0.6045628018542724, 0, 7720, 9, 6, 20, 0]
  - [78, 2.8240672375572378, 0.7387048728882533, 0.5824693653475579, 0, 7823, 10, 6, 20, 0]
  - [79, 2.8240672375572378, 0.6482532861066617, 0.5415585797147433, 0, 7900, 8, 6, 20, 0]
  - [80, 2.8240672375572378, 0.6341358372233742, 0.5302389450817527, 0, 8000, 7, 6, 20, 0]
  - [81, 2.8240672375572378, 0.6218739696111903, 0.5482336689794286, 0, 8100, 7, 6, 20, 0]
  - [82, 2.8240672375572378, 0.6401354185178506, 0.5446048017500792, 0, 8200, 8, 6, 20.01, 0.01]
  - [83, 2.8240672375572378, 0.7163897262731196, 0.5801009739006612, 0, 8300, 7, 6, 20.03, 0.03]
  - [84, 2.8240672375572378, 0.6166595595203922, 0.6185860011635766, 0, 8400, 9, 6, 20.14, 0.07]
  - [85, 2.8240672375572378, 0.646963528555242, 0.5845258476644671, 0, 8500, 10, 6, 20.26, 0.13]
  - [86, 2.8240672375572378, 0.6204402129150696, 0.5766280788871315, 0, 8600, 10, 6, 20.08, 0.04]
  - [87, 2.8240672375572378, 0.6830190095364271, 0.600873456263556, 0, 8700, 9, 6, 20.26, 0.13]
  - [88, 2.8240672375572378, 0.5953676994316767, 0.5669214971001779, 0, 8800, 9, 6, 20.3, 0.15]
  - [89, 2.8240672375572378, 0.6004191519014956, 0.5714973613156379, 0, 8900, 9, 6, 20.3, 0.15]
  - [90, 2.8240672375572378, 0.6677750021968936, 0.607791683820509, 0, 9000, 8, 6, 20.28, 0.14]
  - [91, 2.8240672375572378, 0.6082073033308977, 0.6101987474906736, 0, 9100, 9, 6, 20.3, 0.15]
  - [92, 2.8240672375572378, 0.6052978882587765, 0.5994834133874876, 0, 9200, 7, 6, 20.3, 0.15]
  - [93, 2.8240672375572378, 0.6481467233461861, 0.5660122042627111, 0, 9300, 4, 6, 20, 0]
  - [94, 2.8240672375572378, 0.5670445959743696, 0.5152215856948226, 0, 9400, 4, 6, 20, 0]
  - [95, 2.8240672375572378, 0.6143861376176584, 0.49752595648339065, 0, 9500, 4, 6, 20, 0]
  - [96, 2.8240672375572378, 0.5838086139717744, 0.5000644484540292, 0, 9600, 6, 6, 20, 0]
  - [97, 2.8240672375572378, 0.7080303414411744, 0.6081311561300545, 0, 9700, 7, 6, 20, 0]
  - [98, 2.8240672375572378, 0.7934717104814157, 0.6224475285812582, 0, 9800, 10, 6, 20, 0]
  - [99, 2.8240672375572378, 0.6209670496711075, 0.5812479841497407, 0, 9900, 10, 6, 20, 0]
# checksum ef3e98401442455e
