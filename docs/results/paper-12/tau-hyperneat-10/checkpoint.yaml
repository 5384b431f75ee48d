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

rng: 17381230412995507094 10707866600984514994 1310182974816884010 7382995345217978616 17571679793811747747 16222878200673704242 4811652179277302180 14839918366254030964 3982745615017174470 10858757091453475763 4248724168440939342 15721652975166785458 15670110383886654805 13659305697416318457 2357173187044306466 10882146286407855343 18095025421085220960 2899675470660447233 5173775653655984856 4810701430527447718 16549868197965463755 407205250469508098 8323702800971967381 15305962241889773034 14297545647568415414 9966631263832039550 13812031150496715392 3962662144630691260 9523476584173365350 5984231750309332331 4125179021607276607 17266313431987888089 7779223367997898122 288041582437025525 9097838316913793656 14248956043423918541 11183573019522103337 11256065367811616528 9469827834991382460 9673997656804978832 4076832470282995299 11763667367746138270 6010838692426730184 17991314856023521767 12262981619905245655 5946206513180881145 6297113587104201393 15722425814534122632 13925217002201949679 12470988501822681627 3792607550477532012 6001944805164001478 4983100210044869706 7023604875113961888 15123022549044426721 9554681716034405837 16335723108942607489 12455452614201491044 6423884839294430210 12070280595419011729 16276558574696602708 14282642486775686527 14982315975577807857 17987237517954557133 12310634150558225582 9877466037100298519 2772502142402390101 6725339169361587081 17161897505876542859 2407929888166636235 5034880387517901775 9306897076825070394 874448244903946770 16820519114527960990 5820293494271674477 14669939484553594759 3553020923010189228 7526609930569894097 3590930582850916107 4201448619410180286 4258456267691159952 11433785846324645728 14039495886979038513 15807522506947720671 6286920761675071073 12497926989810662999 3055157224261924579 1028577702641019536 13073788474624149943 15473669721520151972 4167855714969562771 16943619229194131115 15962021414897777642 4988794541000087952 9043035044084489151 11454951361930034744 17118686484715629614 3470458105724472314 12570601861375888410 5831800225435678936 12596671708646293562 2023404759120973573 5017685671078164438 16616281364719218586 15931041052212331821 1862300324096200587 18358792255632343205 6261497616089160142 17606713177863496953 1710824731411553387 4585767353351412675 3212324713591878046 14666072980843214956 12275307247086436880 16402631879730763249 7315316869280062117 7579679728494711799 16209285188578768929 8680106394381410659 8363052123824160685 15102768736714272642 2924043943560514867 12511319814284833824 15854882680938050335 12156775931938939455 11909730023918577618 9788926664155062037 12866964684543560633 2324774597278309460 3298384130799912731 12660445552406379318 5471962172398128325 12617008368278719645 17555123749632799840 3824615300727227215 4950285948219782334 17044601409327835637 4051871337084649558 5994636711703089163 5433227752350524269 11450362597666566307 6061161927888538694 4841558418886021035 14616015149305418461 14176275471732184141 3973200107680415243 17382740217046647712 13181360673485016308 3683406576229273734 6087593185162715185 16312388123281019071 4157035311875512861 3661959804135218949 7233359506411685182 6195053510404465190 345540643888644233 14993153662827498312 3615356578628562068 5783871068581071129 1054568151505846941 14970795669357550980 14057000748356373580 11020781733434707408 7151786597961511590 10294923251290727599 5330682305276629295 11956791478503263900 13561748681621375928 15506149308020268463 10152206432523036581 2469834022807532372 7569314215561188385 8605535858408013489 2794218918892767205 1446866520713568758 12857048973900390917 17635765292447040507 10909131919427391975 16442224071431445964 3313278582876834048 16987628490467849028 15243498828796579750 6175638325444437475 18180825467851974839 3797964567284523714 17446794228458824019 15318364216848961268 14993448988234154630 16929375185352914151 6241198512799771605 9646823229912156428 14177816977802019601 16508698052497141402 15527560579463416511 9510713175967360697 6462457312692646949 3273392058997717756 9899262263180731346 17392219784091950140 24201918201911035 6204477069530889336 3935493776149650008 338718052573186146 14366047803853227138 6661974516100546404 13823512940469368737 12372188684997610366 3043185672582317138 13085604145296231493 6097329368341533631 15640566759136727662 6514210228898907315 16402568175661409144 16709148458185158792 17004519353779042737 12280993186649503823 10940968156933775500 17428561263848868059 18427811657559496449 15746675141059221237 18076767051900118240 12755813446088000737 9041090453804562987 5713683211523401562 11509674060609100531 17354765065486346267 11880753332724719855 10334202500526782944 14310745317579116998 11938948981814376681 15296322955750851819 4580223558656134954 7404920382419936546 16484642946730693873 1630901221562613785 4217609912420786750 13451383430553088490 14891479124900237710 15689183755811520446 13342939629892385483 16081581377941074866 11264968507269036991 11897911004841202874 412304590693286627 6972867139832092656 10407787964254019294 7326643909748013675 4879639086213391532 293351965164974400 8181213750806220715 6274190421922123917 15666786155328891338 9583498696505531181 3169053077633307997 10338737470834096459 17965523164832901777 2195610562989272142 13632063097996028455 3392188512654966143 17402514186136922153 4626221427634934513 13845102659886258711 6688982679027112403 10106516033275846696 8887994304949482096 7517050365443365897 3697572212327769956 6616748463167785958 5417145336828722810 14837211576048188664 2124722820426606591 3334501060739638841 6276107086440656996 8736990354096114197 12664453617295220496 8570733139514552356 10036770067240226209 14013287304803906332 9307731818720997852 9728057934488997348 1641699826588758783 16918888314782253509 1070758860287083712 11280881075499705442 10135468627296433706 937117525184902053 12674598092829898369 7987229887071664468 3907461578711445646 3817392910249055573 8476442724537787248 13672089694262352498 6353331073072339367 5659441968992169213 4738313560500691351 16597918896582172202 6990306780335913191 5134508212455156053 16309250909292725332 13722951371077171108 9966705250337088781 12952590056170771248 9123209177432066284 17975002115211137421 12504792776234881085 10403392891395408616 5978164813318116347 4888290893061138777 3722396124185181393 12960769346990184025 750235628427893840 6669458269680523586 87
next_genome_id: 10100
next_species_id: 144
threshold: 6
innovations:
  next_node: 17
  next_innovation: 36
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 14, 30], [0, 15, 32], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [1, 10, 22], [1, 16, 34], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 12, 26], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [9, 6, 21], [10, 8, 23], [11, 7, 25], [12, 5, 27], [13, 7, 29], [14, 6, 31], [15, 8, 33], [16, 7, 35]]
  splits: [[0, 6, 14], [0, 8, 15], [1, 6, 9], [1, 7, 16], [1, 8, 10], [2, 5, 12], [3, 7, 13], [4, 7, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9412362053946333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.807690784370814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0857794510157546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6281329304175272, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7349600265410288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0825205955993174, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5660233647381063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6122381042009029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9354048269042718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1575766053511074, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1836187302792174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.610581399458453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.552156856549191, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8712190897087215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0020910282135738, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.065088523076468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4863625417412911, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37557967367289846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6896923042505665, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.555168788780362, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4649039192250917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.807690784370814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0857794510157546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6610086573322752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6122070110658315, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7855842894975287, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5660233647381063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3743360697090603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37225893477055205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1140933433752487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1836187302792174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.148037512843441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.552156856549191, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8712190897087215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0020910282135738, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4500917399987907, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0319914611122245, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37557967367289846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09948460769240686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6434632735661596, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5093061699300714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.807690784370814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0857794510157546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6610086573322752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.918522700096468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5890019000761513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5660233647381063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39884848727301303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9354048269042718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1575766053511074, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1836187302792174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.610581399458453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22674920523332442, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8712190897087215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0020910282135738, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.065088523076468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0331951637260652, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37557967367289846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5333139136228053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.555168788780362, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4649039192250917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8819209891807325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0857794510157546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6610086573322752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7349600265410288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0825205955993174, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5660233647381063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3743360697090603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1490980436276137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4689571900594176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1836187302792174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.610581399458453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.552156856549191, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8712190897087215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0020910282135738, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4500917399987907, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0331951637260652, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.40827462331302944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.00982823765065, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5127337950291577, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4649039192250917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2053358951012205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0857794510157546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6281329304175272, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7349600265410288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0825205955993174, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5660233647381063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6122381042009029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9354048269042718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1575766053511074, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1836187302792174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.610581399458453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.552156856549191, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6120342026048924, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0020910282135738, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8975790240309645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.01421724240861455, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37557967367289846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7713360740578686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5127337950291577, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4649039192250917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.807690784370814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0857794510157546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6610086573322752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7349600265410288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0825205955993174, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5660233647381063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3743360697090603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9354048269042718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4689571900594176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2141966704941527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.610581399458453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.199547009633254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8712190897087215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0020910282135738, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4500917399987907, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0331951637260652, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37557967367289846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09948460769240686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5127337950291577, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2125046383058473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.807690784370814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.146942106487493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8874908214707802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7349600265410288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0825205955993174, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5660233647381063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5441967685716108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9354048269042718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7320811235389275, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1836187302792174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.2509861152127115, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.552156856549191, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8712190897087215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0020910282135738, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.065088523076468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.273613627545104, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37557967367289846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.25679047722102916, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5127337950291577, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4649039192250917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.731793245871533, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0857794510157546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6610086573322752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7349600265410288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0825205955993174, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5660233647381063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6122381042009029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9354048269042718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4689571900594176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6231436027986874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.610581399458453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.552156856549191, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8712190897087215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0020910282135738, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9361843799301424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5777239531552407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1411717024528275, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17235230357715353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0628611171097826, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4649039192250917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.807690784370814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12953800851059705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7365143408547874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8676369231751218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0825205955993174, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8027245124745599, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24353820077705635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9354048269042718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.40081130728093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.527805189162774, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.610581399458453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.552156856549191, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8712190897087215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0020910282135738, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.52173576093833, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3604082135249942, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37557967367289846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09948460769240686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5127337950291577, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4649039192250917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.807690784370814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0857794510157546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6610086573322752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7349600265410288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0825205955993174, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5660233647381063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3743360697090603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9354048269042718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.604879909138456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7648160725894831, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.610581399458453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.552156856549191, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8712190897087215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7625539521697795, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4500917399987907, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0331951637260652, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37557967367289846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09948460769240686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5127337950291577, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5832355535400721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4671795788681383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7861215848327046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8660319838769093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1428409173253018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0032623849656748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6996558806093358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3496018200153505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33419798800507494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.005641935297855394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3590660168983987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7915447214038882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4816843755556588, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9906765929134216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0359797182850587, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.292825065507645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8922327413183593, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5064947804811967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3164307382291591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2079832863237732, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5832355535400721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.757757395933925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7861215848327046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7871062988936217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8776905919311861, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0032623849656748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8448981028769492, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3496018200153505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3157025696826894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.005641935297855394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3590660168983987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7915447214038882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4816843755556588, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9906765929134216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0359797182850587, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7709378092127361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8922327413183593, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5064947804811967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3164307382291591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2079832863237732, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2038351216604992, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4671795788681383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2964173044499674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8660319838769093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7763882444516446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.177721418664418, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.565735396244605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8839633318606763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33419798800507494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.005641935297855394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.018905112925730327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7915447214038882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4816843755556588, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9906765929134216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0359797182850587, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.082350937174503, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4530228980623319, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22238659704932495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8918710804868675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.520661589784285, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5832355535400721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4671795788681383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7861215848327046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8252253428870318, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1428409173253018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0032623849656748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5677431630233557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1862203104691175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33419798800507494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.005641935297855394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4014407428765201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7915447214038882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4816843755556588, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9906765929134216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0359797182850587, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.292825065507645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8922327413183593, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5064947804811967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3164307382291591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2079832863237732, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4360787581852411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7131974730997421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.237262604450959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7172350269751688, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2890463755796007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0032623849656748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14264865197382579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9633453486611909, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6569921428238517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.005641935297855394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12378132042699463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4852403218149761, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4636668653094929, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.956411745515648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5445997915588483, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.655474364224937, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9634222263484251, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5502144441387123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1123676243238902, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.96457448673318, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4360787581852411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352018894493395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7861215848327046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8660319838769093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7763882444516446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.177721418664418, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3048505549958312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6631676129111678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5579514202713607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.005641935297855394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08618868890151707, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7915447214038882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5696555272560624, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5084254583620147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.968175425601698, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.655474364224937, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07463395171244191, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5064947804811967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6812313307481691, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.129114294550991, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5595999165515111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352018894493395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7861215848327046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3256151221364827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7763882444516446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7126103803801163, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.011764856502136323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.40204718277847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5579514202713607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.005641935297855394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.018905112925730327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7915447214038882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4636668653094929, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9906765929134216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5296107380184576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.655474364224937, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07463395171244191, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16807482897953507, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9326893270082804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9187306503984718, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5832355535400721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4671795788681383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7861215848327046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14874378370221653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1428409173253018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0032623849656748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6996558806093358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3496018200153505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33419798800507494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.005641935297855394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1591146852889302, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7915447214038882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4816843755556588, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7803692317476056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0359797182850587, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09844848254337024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8922327413183593, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5064947804811967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3164307382291591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8913028869207471, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4360787581852411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7131974730997421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7861215848327046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3256151221364827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1428409173253018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0032623849656748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6996558806093358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3496018200153505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33419798800507494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48820134164958906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3590660168983987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7915447214038882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4816843755556588, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.956411745515648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5296107380184576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8135524088233621, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5739118556179466, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5064947804811967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8487072339112559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9187306503984718, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07094549904306213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352018894493395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7861215848327046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8660319838769093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7763882444516446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.177721418664418, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.011764856502136323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6631676129111678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8953005198239826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.005641935297855394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0621669706705878, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7915447214038882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5696555272560624, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9906765929134216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8742421318988982, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.655474364224937, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07463395171244191, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9030985768266755, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6812313307481691, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.129114294550991, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0680284969609548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4671795788681383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7861215848327046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1033203752682466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1428409173253018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6025844643352223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16521222268597624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3496018200153505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8408731483882381, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.005641935297855394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3590660168983987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2557352586579833, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4816843755556588, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9906765929134216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0359797182850587, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15968539772153686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6274510069663579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5064947804811967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.230676639882751, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2079832863237732, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4360787581852411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7131974730997421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.95512321613877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3256151221364827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7763882444516446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0032623849656748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1783236453008917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.40204718277847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10639484218560302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.005641935297855394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42992283943444587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4852403218149761, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5170867428337673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9095706434478201, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5296107380184576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5114085790605074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4263755954005608, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4603639104979115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8487072339112559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9763985292595931, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4360787581852411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7131974730997421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.823298425468611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8660319838769093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7763882444516446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.177721418664418, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2197062831570646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.40204718277847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33419798800507494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.005641935297855394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07122295734700645, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4852403218149761, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4636668653094929, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.956411745515648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2440515298862358, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.655474364224937, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6860337472907185, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4603639104979115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6812313307481691, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.129114294550991, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9790928056666526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04509143578916697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8722812632061581, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5749710288126924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8184881671718993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1979195059364014, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4394277116984031, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8717085860901908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.036312586430985005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7142852261956996, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.851579066152281, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8976700621685825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.190141910339283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.25421208242427884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2885344433080209, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.818315076282449, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6878311131153225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24964250971354773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34766151102120507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0686328814260266, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9790928056666526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16474135886319569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8722812632061581, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5999081108393436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8184881671718993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1979195059364014, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6006023968830797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8717085860901908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3110321051449927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7142852261956996, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.851579066152281, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8976700621685825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.190141910339283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.01387699114715435, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0633261646924739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.818315076282449, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3407013491199169, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24964250971354773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34766151102120507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0686328814260266, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.25909008700011, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08190749226119165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8331289684630923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5749710288126924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9432127799357116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.935555512117391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4394277116984031, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1488851773075313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05562924511211656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9084951187085508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.1052395987675663, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.047982272435656115, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6081223968119622, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7333057388224364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.26508306875167886, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.416345822604843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6878311131153225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43091583290436664, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34766151102120507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4737730921222676, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8985174748682208, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04509143578916697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8331289684630923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5749710288126924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8184881671718993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.935555512117391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.635903679940618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1488851773075313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05562924511211656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7083979894412479, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.1052395987675663, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.047982272435656115, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.190141910339283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7333057388224364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.012256631504049098, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0748737062500866, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6878311131153225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.218421094180723, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34766151102120507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3679570174183693, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9790928056666526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04509143578916697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8722812632061581, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3370172113213403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7874123578495629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2872079815347053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4394277116984031, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49656204792920966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5941838342230471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.26481909667158077, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.2393148894140142, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2449587681141312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.190141910339283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7333057388224364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.012256631504049098, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3468025745801127, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.038742340925348784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24964250971354773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34766151102120507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3160949236873594, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.384334256944287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22317965150528488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.013055917550721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5749710288126924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9179423485199005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5363786256126879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4394277116984031, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49656204792920966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05562924511211656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.26481909667158077, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.157085611718453, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5745841881332905, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2908751298466776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7333057388224364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.901090893104692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0748737062500866, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6878311131153225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24964250971354773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12588119648844137, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4737730921222676, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.085131560962874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08190749226119165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8331289684630923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5749710288126924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9179423485199005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9478215548779241, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4394277116984031, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1488851773075313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05562924511211656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.26481909667158077, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.2393148894140142, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.047982272435656115, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.190141910339283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7333057388224364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.012256631504049098, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0748737062500866, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6878311131153225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.019358433294027755, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34766151102120507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.570879058691848, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.25909008700011, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04509143578916697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8722812632061581, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5749710288126924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9179423485199005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.935555512117391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.809638898889492, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1488851773075313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05562924511211656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.067262908369287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.2393148894140142, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8976700621685825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.918304030586732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3330504434688931, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.012256631504049098, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3701891992380837, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6878311131153225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24964250971354773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34766151102120507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4737730921222676, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.182401089569208, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08190749226119165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8722812632061581, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2634013874802976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8266964501978364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1979195059364014, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4394277116984031, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8717085860901908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18342932995816208, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7142852261956996, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.851579066152281, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2993164803284589, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.190141910339283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.25421208242427884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.26508306875167886, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0748737062500866, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.044382614627256345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43091583290436664, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34766151102120507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0686328814260266, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.25909008700011, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08190749226119165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8331289684630923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5749710288126924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8184881671718993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6322351352520619, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4394277116984031, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1488851773075313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.036312586430985005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2274588364023822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.851579066152281, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.047982272435656115, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.190141910339283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.25421208242427884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.26508306875167886, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0748737062500866, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6878311131153225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24964250971354773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5084636288126916, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4737730921222676, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.612189248011716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04509143578916697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8722812632061581, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5749710288126924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.510562724563839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1979195059364014, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1156267544649394, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8717085860901908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.036312586430985005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7142852261956996, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.331337125564369, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8976700621685825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6172190915901914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43517962403593247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2885344433080209, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.818315076282449, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6878311131153225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19024100496956386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34766151102120507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0686328814260266, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.25909008700011, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16142097425533697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8722812632061581, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5749710288126924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8184881671718993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.935555512117391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4394277116984031, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1488851773075313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.40113970779358715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.26481909667158077, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.091402811102888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.493739165642062, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.160378817464914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7333057388224364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.012256631504049098, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1184458696710458, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2320873463091293, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6558011242135182, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2861010177416448, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5719702789086822, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6157077552468952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04509143578916697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6277758248061984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5749710288126924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3408517670732665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1685429344444378, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4394277116984031, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4151500858668187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.018959199467671044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9510625210111553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.708790058459492, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8976700621685825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.190141910339283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43399464432985774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.012256631504049098, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3468025745801127, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1269919527385276, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796047149760706, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34766151102120507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4445771123273627, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9790928056666526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04509143578916697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8722812632061581, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6761002157164728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9179423485199005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.935555512117391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4394277116984031, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.559559532764374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.767821694815253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2611342304419838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.2393148894140142, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8976700621685825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.190141910339283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7333057388224364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6269522647044858, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8092078319624099, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6878311131153225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24964250971354773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34766151102120507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7379159802966022, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9790928056666526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04509143578916697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8722812632061581, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5749710288126924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9179423485199005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.935555512117391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4394277116984031, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5300483669033055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.525664371402335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4069823615939782, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.2393148894140142, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.210353695023688, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7456405673908162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7384503342862885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5874435013218429, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3468025745801127, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6878311131153225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24964250971354773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34766151102120507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.585751923102147, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4616626743296703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04509143578916697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7091679716610882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5749710288126924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8184881671718993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1979195059364014, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4394277116984031, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8717085860901908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05562924511211656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2322000579796408, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.1052395987675663, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0630077695271334, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1362133861655366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.25421208242427884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2885344433080209, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0748737062500866, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6878311131153225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24964250971354773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34766151102120507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4737730921222676, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3618252405064332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.649583210728758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7641810244005157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3423756914730807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47901568028390656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.85378611194722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39915864130948503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.034650630800061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.933266160936708, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9042815788085261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3171947124396084, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.01876689067787829, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7353673771865237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7195069639845344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.043373273533424295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.783009190690573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6954933242886723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22114307399172745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.072842107620696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24136210009968184, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3618252405064332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.649583210728758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31348091059140903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3423756914730807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9151185897188938, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9276731093022015, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39915864130948503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.034650630800061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1007020476725855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9042815788085261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3067761840925955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24039185029384133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7353673771865237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.199979017023407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20761013072750073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.57477264623389, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3191140005241193, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5130046277427195, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.226517617184789, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14471088752614636, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3618252405064332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.615087274452839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.036179807037211076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9067911765584482, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47901568028390656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9276731093022015, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.404950826725933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0871446813105533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4847081741307306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14585617011537155, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.179217121400803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.01876689067787829, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7353673771865237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.199979017023407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20761013072750073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.243057089919266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3191140005241193, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6809878817142828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.121993262533182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.153794273139534, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1056015541576394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.649583210728758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7641810244005157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5235794600187904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8488854124062575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7749033792523778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33751994162440924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1299167177581737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.933266160936708, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9042815788085261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3171947124396084, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.01876689067787829, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8985448036211675, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7195069639845344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7935377627408815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.783009190690573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6954933242886723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22114307399172745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.072842107620696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7345806638732035, enabled: true}
  - id: 10043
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3618252405064332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.156227473432851, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.35696132816523635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3423756914730807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8784932188231045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9521449644241073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39915864130948503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.034650630800061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.933266160936708, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9876644453591037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3171947124396084, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.01876689067787829, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7179815681141073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.199979017023407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4814173816804218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9983763439793085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3406143348745756, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5130046277427195, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6439538984748747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24136210009968184, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3618252405064332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.649583210728758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29408983008182643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9067911765584482, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47901568028390656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.167789410276744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13802477646946748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0354158145231154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.203736607145926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9042815788085261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3171947124396084, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.30687706739410814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7353673771865237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.199979017023407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7991885615320319, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.783009190690573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6954933242886723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7547263403668312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.072842107620696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08862152984455463, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5952885049358331, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.649583210728758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7641810244005157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3423756914730807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47901568028390656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.85378611194722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39915864130948503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.034650630800061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3847341488218192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9042815788085261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3171947124396084, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6040230802629087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8522522238487142, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7195069639845344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.043373273533424295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.783009190690573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6954933242886723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22114307399172745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.7038753239251756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24136210009968184, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10920607743360922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.649583210728758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7641810244005157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5235794600187904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3792194308376222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5691253608006903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39915864130948503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0257002637009136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.780579373995857, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9042815788085261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.3706291207625005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.01876689067787829, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5513329802374005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7195069639845344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.043373273533424295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.783009190690573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6954933242886723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22114307399172745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01964328002450344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24136210009968184, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3618252405064332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.742426879783574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.036179807037211076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.346076039687305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47901568028390656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.2606819484362877, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13802477646946748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3030553373792706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1007020476725855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9042815788085261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0633496787615555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.01876689067787829, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5584329070054195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.199979017023407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20761013072750073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.783009190690573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6954933242886723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.29584720427065164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.072842107620696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08862152984455463, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3618252405064332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.742426879783574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.35696132816523635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9067911765584482, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47901568028390656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9521449644241073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.553429148916307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3030553373792706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8827184714854208, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9042815788085261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3067761840925955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.01876689067787829, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8762624888123398, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.199979017023407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20761013072750073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.18844410574561, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3191140005241193, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7840791389909587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.121993262533182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08862152984455463, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3618252405064332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.289891659883549, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.036179807037211076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36155045228001803, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47901568028390656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.85378611194722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18668172409989126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.034650630800061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.392417696698418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7678473999673135, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3171947124396084, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.30687706739410814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4183957413330245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.199979017023407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1785479518563478, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.783009190690573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.994310687064898, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0401288166384271, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.072842107620696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08862152984455463, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3618252405064332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.958432255810243, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7278748842555881, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5782604847043962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47901568028390656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9521449644241073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39915864130948503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.034650630800061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.114759956156079, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7387236443601677, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3171947124396084, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.01876689067787829, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2692412419838543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.199979017023407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.25915931112925206, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.18844410574561, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3191140005241193, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5130046277427195, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6439538984748747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005992717271169734, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3618252405064332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.426632146142915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.00019573217974400148, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3423756914730807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32761610436135896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.85378611194722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39915864130948503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02064848811736275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.933266160936708, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9042815788085261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3171947124396084, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.01876689067787829, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03322855169599348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7195069639845344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.043373273533424295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.783009190690573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.20767889420666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22114307399172745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.072842107620696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24136210009968184, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3618252405064332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.458310828018231, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7641810244005157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5676479485874597, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47901568028390656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.85378611194722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39915864130948503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.034650630800061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.933266160936708, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9042815788085261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3171947124396084, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.01876689067787829, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7353673771865237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7195069639845344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9529529952138265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.633372028944247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6954933242886723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44986432132725246, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.859043657736958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24136210009968184, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3618252405064332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.649583210728758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09950967252463977, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9067911765584482, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47901568028390656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.85378611194722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13802477646946748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.034650630800061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5082505385503517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9042815788085261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3171947124396084, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7969519691179934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6128692046120023, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.25744399065969237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5081471745438265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.783009190690573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6954933242886723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.29584720427065164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.144359056850647, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08862152984455463, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3618252405064332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.102845807562591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33081984724767416, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43926361084633725, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47901568028390656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0098515930004024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13802477646946748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.334206592434649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6482164833830342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9042815788085261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3171947124396084, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.30687706739410814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7353673771865237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.199979017023407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5081471745438265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.764172319285226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0907108399428744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.29584720427065164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.072842107620696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08862152984455463, enabled: true}
  - id: 10055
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9940648441338125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.649583210728758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0010594536033642354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3423756914730807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47901568028390656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9521449644241073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39915864130948503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8901028770797849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.780579373995857, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.303165867710415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9770313820196552, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.01876689067787829, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7353673771865237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6326167172031565, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.043373273533424295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.783009190690573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6954933242886723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5130046277427195, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6439538984748747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24136210009968184, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5213547376685197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1161079853031448, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.383727710919874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4319507034163483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8289203826984901, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38232234080369004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5763159759653713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2554223131923536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7188681964305911, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08096290675876672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12273859318496738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.9996218427328643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2215560380216646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37285444149243396, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5898403793731635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2420861220740216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.158557653019232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.000126189909916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.634914243724511, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6135363636974103, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5213547376685197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06256282712311112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7586739668328653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4319507034163483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4883468188990879, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8696684276751587, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7957989808186199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2554223131923536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6619483312696257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8347091600948902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7703925347926632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.9789078981774266, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3038107495794458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20812825041270389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0654409742187931, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0897991946544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7960754471635714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.000126189909916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.634914243724511, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5539398549378847, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5213547376685197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06256282712311112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.693771538174144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6775242560647983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3410794500363024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38232234080369004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3678779474306664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2554223131923536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6479825471099218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.275197219723312, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7703925347926632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.146314560880545, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8606213228658506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37285444149243396, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.26452007409332906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1842039650771956, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.158557653019232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.412989930479609, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.634914243724511, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.057890182832652515, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5213547376685197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1161079853031448, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.980450441709728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.584942640529642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3884356740238799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38232234080369004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7175177780123294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.461353761882158, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7188681964305911, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08096290675876672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5035597940702026, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.6566248765793583, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3038107495794458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2537745768502733, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03324834523755238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2420861220740216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.158557653019232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3938644762350807, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1314529180653428, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5402813490137723, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.637857360340984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6215127739724303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.693771538174144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4319507034163483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8289203826984901, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6801791484654458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5763159759653713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2554223131923536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7188681964305911, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08096290675876672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7703925347926632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.9789078981774266, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3038107495794458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20812825041270389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5898403793731635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2420861220740216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6584090400588096, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.000126189909916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7658372357576948, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24068357437807997, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5535619835696073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1161079853031448, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.383727710919874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4319507034163483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8289203826984901, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38232234080369004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5763159759653713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2554223131923536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7188681964305911, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1916231852692492, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12273859318496738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.9996218427328643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2215560380216646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37285444149243396, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6127673840122043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1405788046700716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.158557653019232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.000126189909916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3554092024366242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6135363636974103, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5213547376685197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10160310286420399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.693771538174144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4319507034163483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2050320303101645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8696684276751587, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9218630398138985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2554223131923536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9571047260018828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40696684509873954, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7703925347926632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.4498458074474945, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3038107495794458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37285444149243396, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3213309148367697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0897991946544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7123028313474409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.000126189909916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.634914243724511, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9091468085390068, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5213547376685197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.106924862539354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.801698451661928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5056110450121882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8289203826984901, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8696684276751587, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.906679883512045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2554223131923536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7628336577642436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10982067340406698, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.403062790934142, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.9789078981774266, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3038107495794458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37285444149243396, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8105040639388472, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0626114438485215, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.158557653019232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9292148823609263, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8079118038009503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5402813490137723, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5213547376685197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.42829022863412564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.693771538174144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4319507034163483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2788052400395076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8696684276751587, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7957989808186199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2554223131923536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7399192684579349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8347091600948902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7703925347926632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.095929134606053, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.362180620752382, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20812825041270389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6216594884170007, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2749804270040324, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3745539727746358, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.270038549200255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.36556368448026666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6188822676831671, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5213547376685197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7673326585092931, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.383727710919874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4319507034163483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6678885352671533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2576272829566348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5763159759653713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2554223131923536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0489353865565334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.004187585082801565, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7836760865499102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.9996218427328643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2215560380216646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37285444149243396, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5898403793731635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5130313431047182, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.158557653019232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9543869848475863, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.634914243724511, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6135363636974103, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5213547376685197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1161079853031448, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.739983291029048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.584942640529642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2291452067999642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38232234080369004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3847517632187945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2982534177559932, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7188681964305911, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08096290675876672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6443858955506374, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.9789078981774266, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3038107495794458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20812825041270389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8105040639388472, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7721804069707923, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7960754471635714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.000126189909916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8079118038009503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5402813490137723, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5213547376685197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.006245490829206855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.693771538174144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4319507034163483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0068377493169973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8696684276751587, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0314935544289354, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.549242392590596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9571047260018828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40696684509873954, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7703925347926632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.6566248765793583, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3038107495794458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06079387357935606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6216594884170007, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4223169184572422, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8573151717325942, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.591527637686799, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.634914243724511, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9091468085390068, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5213547376685197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6322386261129243, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.383727710919874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.678937540922159, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8289203826984901, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38232234080369004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5763159759653713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2554223131923536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5415622116144032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6948512277818827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12273859318496738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.9609740075346584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2215560380216646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4664658873314298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.661709116585864, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1548419611736227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.158557653019232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1585701764284944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.29777408455186105, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6135363636974103, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6421189008885335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11935056427406565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.693771538174144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4319507034163483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8289203826984901, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.024331994353839, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7957989808186199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.277187352914534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7188681964305911, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8347091600948902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7703925347926632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.6566248765793583, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3038107495794458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37285444149243396, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03324834523755238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0897991946544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5547879257123283, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6279308477843921, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.38124851876697313, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.546835520927648, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5213547376685197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1161079853031448, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.383727710919874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4319507034163483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8289203826984901, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38232234080369004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0090177270597824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2554223131923536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7188681964305911, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08096290675876672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12273859318496738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.9996218427328643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2215560380216646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37285444149243396, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1437657945084404, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2420861220740216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.158557653019232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.703721155051948, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5544089610474981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5561526465538426, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.913904241267279, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06256282712311112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.953303315327794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4319507034163483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8289203826984901, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4019769404508473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7957989808186199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.269107771048707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6619483312696257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.543622898655019, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7471160029012137, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.9789078981774266, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3038107495794458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20812825041270389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3077238643276194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0897991946544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7960754471635714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5637357845985209, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.634914243724511, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9715068498005981, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5213547376685197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1161079853031448, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.848718605761523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4319507034163483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8289203826984901, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38232234080369004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5763159759653713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2554223131923536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7087432685388312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6447854764350858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12273859318496738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.9996218427328643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3448070121386995, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37285444149243396, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5151183410580087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2420861220740216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2241691990607033, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.000126189909916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.406034822471383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6135363636974103, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5213547376685197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06256282712311112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.346546722976619, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.686276660295402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9199552303214033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38232234080369004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5763159759653713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2554223131923536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6619483312696257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8763706913330191, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2489065624593182, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.9789078981774266, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3038107495794458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37285444149243396, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0862725873895489, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2420861220740216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7960754471635714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.000126189909916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.634914243724511, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6135363636974103, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.6521674102713537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06256282712311112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5204544731986069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.143310941677915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8289203826984901, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5118318108112121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2917979165025835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8428517873842197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5907700907352258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8347091600948902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7703925347926632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.9789078981774266, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3038107495794458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20812825041270389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8105040639388472, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.822943997071043, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9529100901632377, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.000126189909916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.634914243724511, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5423802618246563, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5213547376685197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06256282712311112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.693771538174144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4319507034163483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.191504090080811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8696684276751587, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3927621383906268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5023220577660084, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8143544882413305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40696684509873954, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7703925347926632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.6566248765793583, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3038107495794458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7312862631857366, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6216594884170007, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0897991946544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7173929278541302, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.000126189909916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.634914243724511, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9091468085390068, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5213547376685197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06256282712311112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.693771538174144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.584942640529642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8509482163225444, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8696684276751587, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0314935544289354, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2554223131923536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4256045727719853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02092742692514997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7703925347926632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.6566248765793583, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3038107495794458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.31373144282996046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03324834523755238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0897991946544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.158557653019232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.000126189909916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.634914243724511, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.172228022033955, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5623233738917661, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20048851232044207, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.485959051288278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4319507034163483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8289203826984901, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8696684276751587, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5763159759653713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.36546822398231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3632712997380462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8347091600948902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7703925347926632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.573518625844885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3038107495794458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6601750187017961, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0565704354966875, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0897991946544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7960754471635714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.000126189909916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.634914243724511, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6135363636974103, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7524092979265329, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03744135287212558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2118282671595746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8381152752288865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.245589454491731, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.065293793508504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8968735843984635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7203078933841898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2550714510232373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0001016490283514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7788934995445507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2590480993026723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.790198748730056, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6932668741821004, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9532587063871568, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.865814499206615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6559847664682121, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09265265900623315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0718516973356413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2947433278583795, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7524092979265329, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4773396458200201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2118282671595746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1333327813915104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3905612795929265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.209089828681332, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9796891060779839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7330034119357256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2550714510232373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0001016490283514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7788934995445507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2590480993026723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.790198748730056, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6932668741821004, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6064137434660162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3958240238574833, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.606483659597898, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8117001221078803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0718516973356413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3951030879937498, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6681575610971358, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03744135287212558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2118282671595746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8923261477565545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5884860639221587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.770718811731952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8855005732856887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28584794305241107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2550714510232373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0001016490283514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7788934995445507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2590480993026723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.790198748730056, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6932668741821004, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9532587063871568, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3941161881312096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3234167044617486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.693663969157416, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0718516973356413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2947433278583795, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7524092979265329, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03744135287212558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2118282671595746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8381152752288865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.621642736841851, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.065293793508504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5541113826851584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7203078933841898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9996434117134299, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.093878012778279, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7788934995445507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2590480993026723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.208074154351778, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6932668741821004, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9532587063871568, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.865814499206615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6559847664682121, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09265265900623315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0718516973356413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2947433278583795, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6681575610971358, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0733569611360071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2118282671595746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8381152752288865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.496565221586396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.587405707717728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8968735843984635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9470956514574236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2550714510232373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0001016490283514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7788934995445507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3143979249575055, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.790198748730056, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0248636963787323, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7838950474009063, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3941161881312096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27141177892392343, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2936000981556476, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.9767006083062304, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5916807911822706, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6681575610971358, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03744135287212558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2118282671595746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6775400080001803, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.496565221586396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.065293793508504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8855005732856887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4168961595031969, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23449865636521539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4718597188320993, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9210110259695924, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2590480993026723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.469363123254883, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0248636963787323, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.004701306594533383, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3941161881312096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.280551170607846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09265265900623315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0718516973356413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5916807911822706, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8508158328975022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03744135287212558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8474129035883395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8923261477565545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.496565221586396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9142833570218816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8855005732856887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4168961595031969, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2550714510232373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1873780828099958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7788934995445507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2590480993026723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.790198748730056, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.40281765155065463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3229595379485586, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8127184714092938, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.149119588130847, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09265265900623315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0718516973356413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5916807911822706, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7524092979265329, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25993600119803173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2118282671595746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8381152752288865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.245589454491731, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11900756562735215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6526295101817863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9471158455343062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2550714510232373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.681269237646134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4159835389357287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2590480993026723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.790198748730056, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5637427455379939, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9532587063871568, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.865814499206615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6559847664682121, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09265265900623315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0103614377698396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4288732954355963, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7524092979265329, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.752922746370452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8474129035883395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8923261477565545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.496565221586396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3593112465502655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6180448528152436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7203078933841898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2550714510232373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0001016490283514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3778648424039173, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2590480993026723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3005971090318575, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6932668741821004, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9532587063871568, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.865814499206615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2505870508827064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09265265900623315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0718516973356413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5916807911822706, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6681575610971358, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03744135287212558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8474129035883395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8923261477565545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.208630428689979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.065293793508504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3150287804780774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4168961595031969, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2550714510232373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0001016490283514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7788934995445507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2590480993026723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.790198748730056, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0661411913934389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4616809145845248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.245478979836281, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7398179518455601, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09265265900623315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14737282753608438, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3617573927244824, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05218011984093901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9374958230299459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.211601394732934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.066574555952719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7280839460239124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.85378611194722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39915864130948503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.034650630800061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1271586827145224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9682959131662359, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9925396783604975, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1319138144079903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0041724463035928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.23371207904413582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11510564244771343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.783009190690573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1618701880618953, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.414477790699945, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.544228289174151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8940703923949106, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05218011984093901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8865366306563995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7750652992121112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.066574555952719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7280839460239124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.85378611194722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46465084981855487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.034650630800061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.559816389437721, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0560130828657515, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9925396783604975, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1319138144079903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0041724463035928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4209212588761486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11510564244771343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.783009190690573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1366515848640084, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.414477790699945, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.544228289174151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8940703923949106, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05218011984093901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9374958230299459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.211601394732934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.066574555952719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7280839460239124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.862393549900803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39915864130948503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.034650630800061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1271586827145224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16479476081652272, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1669708992988628, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2170306768499988, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0041724463035928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.23371207904413582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39141141151544107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.783009190690573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6954933242886723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.414477790699945, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.544228289174151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24136210009968184, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05218011984093901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9374958230299459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.211601394732934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2762341470036052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.397909118164821, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.85378611194722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39915864130948503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.034650630800061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8071301135914626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2475200315822885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9925396783604975, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1319138144079903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.885292129646905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.23371207904413582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11510564244771343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.783009190690573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7313613177406344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.640180615447371, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.544228289174151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8940703923949106, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6871664466012908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.51142701997993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06406745002661374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3423756914730807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2008243212953524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.493407471062159, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2262641286505274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7109115246933342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1271586827145224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6006925726958035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0793922643728258, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.01876689067787829, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5014287747604851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0702321256686895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39141141151544107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.783009190690573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.227627228108023, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.414477790699945, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.544228289174151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6584065110149937, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05218011984093901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9633931283586817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0298954203648862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3511603879452583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7280839460239124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.85378611194722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39915864130948503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.034650630800061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1271586827145224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40049942461286125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9925396783604975, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12108769064927485, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5014287747604851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.23371207904413582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39141141151544107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.783009190690573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6954933242886723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1259326938054155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1742586576032514, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5118049230580326, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05218011984093901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9374958230299459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04510955823615101, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.066574555952719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7280839460239124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.85378611194722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2358281116525907, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.034650630800061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1271586827145224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9682959131662359, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9925396783604975, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1319138144079903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0041724463035928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.23371207904413582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3144575434462373, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.783009190690573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1618701880618953, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7446624708335083, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.544228289174151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8940703923949106, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05218011984093901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7650496682689132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.211601394732934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.066574555952719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7825545313976661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5644086563607584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39915864130948503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.034650630800061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5088797370737725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.75306623657401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9925396783604975, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1319138144079903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0041724463035928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.23371207904413582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9259860052513285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.783009190690573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1618701880618953, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9454035017096725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5607266157755287, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9160120811347887, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05218011984093901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9633931283586817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06406745002661374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3423756914730807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2008243212953524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.493407471062159, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5438145825572126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.034650630800061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1271586827145224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6006925726958035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0181327227265529, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5875647792210874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5014287747604851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.199979017023407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39141141151544107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.783009190690573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6954933242886723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2413788954860978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.544228289174151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.386601518750864, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05218011984093901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9633931283586817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06406745002661374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3423756914730807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.43542549377946704, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.493407471062159, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9888636789144489, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.034650630800061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1271586827145224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2586177538156944, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1669708992988628, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.01876689067787829, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5014287747604851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5407525836165357, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39141141151544107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.783009190690573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6954933242886723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5425555422559196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.544228289174151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24136210009968184, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05218011984093901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9633931283586817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3089729326867271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3423756914730807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9372148636464714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.192549749850359, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9888636789144489, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2080611754202384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6158377275739304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37774735364479617, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8356002382956713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7585193506586736, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5014287747604851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.199979017023407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.649274588074067, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.804121037975103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.435657273470647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.414477790699945, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.544228289174151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24136210009968184, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38244716488425173, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9374958230299459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8228365389663617, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.066574555952719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4188592734728298, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2591630942770615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39915864130948503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.034650630800061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0110884098686928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9682959131662359, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2018291825786156, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1319138144079903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2927189277576563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.23371207904413582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06536287063533561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.783009190690573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1618701880618953, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9808172870409833, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.544228289174151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8940703923949106, enabled: true}
species:
  - id: 62
    best_fitness: 10
    last_improved: 70
    created: 44
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009]
    representative:
      id: 9909
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.862022141231065, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.7372048147255494, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.0857794510157546, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6610086573322752, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.7349600265410288, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.0825205955993174, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.12257069235901064, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3743360697090603, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.8024326484476174, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.7498097009657507, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6267124991709349, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.610581399458453, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.552156856549191, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.3615429184134227, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8032543754406187, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.4500917399987907, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2616226104191878, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.2553355052240631, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0111920270196368, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.01501526554118704, enabled: true}
  - id: 113
    best_fitness: 8.32894891315426
    last_improved: 91
    created: 79
    members: [10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022]
    representative:
      id: 9920
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5832355535400721, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4671795788681383, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.7861215848327046, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8660319838769093, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5076602328631299, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.5171392041233323, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.011764856502136323, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.40204718277847, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.33419798800507494, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.005641935297855394, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.25226405971439547, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.7915447214038882, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.5696555272560624, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.5482454924534492, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.0359797182850587, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.655474364224937, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8922327413183593, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9713419536172658, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.07500312852477287, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.2079832863237732, enabled: true}
  - id: 117
    best_fitness: 10
    last_improved: 90
    created: 81
    members: [10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038]
    representative:
      id: 9930
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.25909008700011, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.04509143578916697, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8722812632061581, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.8666168825070106, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.8184881671718993, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.1979195059364014, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.590550707090724, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8717085860901908, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.44094566069661806, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7142852261956996, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 3.2393148894140142, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3764479273368882, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.2929695553231206, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7333057388224364, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2885344433080209, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.818315076282449, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6878311131153225, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8065317171868873, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.34766151102120507, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0686328814260266, enabled: true}
  - id: 118
    best_fitness: 10
    last_improved: 97
    created: 81
    members: [10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055]
    representative:
      id: 9957
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9940648441338125, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.649583210728758, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7641810244005157, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.5235794600187904, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.47901568028390656, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.773301279344666, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.39915864130948503, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0257002637009136, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.780579373995857, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9042815788085261, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.3171947124396084, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.01876689067787829, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7353673771865237, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.7195069639845344, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.043373273533424295, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 4.783009190690573, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.6954933242886723, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.22114307399172745, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -4.072842107620696, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.24136210009968184, enabled: true}
  - id: 119
    best_fitness: 10
    last_improved: 97
    created: 82
    members: [10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10075, 10076]
    representative:
      id: 9978
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.6348277542610132, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1762570312162106, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.693771538174144, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.7374878708291095, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8289203826984901, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8696684276751587, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.906679883512045, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4739249353584445, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7837189511039317, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.08096290675876672, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.3211322050238078, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.5412571514669047, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3038107495794458, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.37285444149243396, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.07042604907676553, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.2927788397615245, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.2822661456854192, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.000126189909916, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8501487643381082, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4924433618428985, enabled: true}
  - id: 124
    best_fitness: 8.932695943641939
    last_improved: 94
    created: 85
    members: [10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086]
    representative:
      id: 9983
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.3240680708194419, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.03744135287212558, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.2118282671595746, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.8381152752288865, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.392743375520986, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.537442443668235, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8968735843984635, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.7203078933841898, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2550714510232373, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.6903042985621866, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8700420007104797, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8577450558059214, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.790198748730056, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8480585925104718, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8311639941832245, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.865814499206615, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.6559847664682121, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.09265265900623315, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -3.0718516973356413, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.2947433278583795, enabled: true}
  - id: 140
    best_fitness: 3.419625609431684
    last_improved: 99
    created: 98
    members: [10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9998
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.287017868631684, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8825814012973688, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.2649925273452667, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2456627011567531, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.12639941566516305, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.85378611194722, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.39915864130948503, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.405803649655693, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.1271586827145224, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9682959131662359, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.1347600388231245, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.1282312070092786, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7353673771865237, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.199979017023407, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.4786122113167712, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 4.5530384127300065, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.6954933242886723, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.414477790699945, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.544228289174151, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.3424578946886201, enabled: true}
  - id: 141
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10074]
    representative:
      id: 10074
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.6521674102713537, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.06256282712311112, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5204544731986069, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.143310941677915, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8289203826984901, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5118318108112121, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.2917979165025835, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8428517873842197, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5907700907352258, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8347091600948902, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7703925347926632, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.9789078981774266, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3038107495794458, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.20812825041270389, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8105040639388472, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.822943997071043, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9529100901632377, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.000126189909916, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.634914243724511, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5423802618246563, enabled: true}
  - id: 142
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10077]
    representative:
      id: 10077
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5623233738917661, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.20048851232044207, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -5.485959051288278, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.4319507034163483, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8289203826984901, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8696684276751587, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.5763159759653713, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.36546822398231, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.3632712997380462, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8347091600948902, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7703925347926632, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -4.573518625844885, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3038107495794458, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6601750187017961, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.0565704354966875, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.0897991946544, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7960754471635714, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.000126189909916, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.634914243724511, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6135363636974103, enabled: true}
  - id: 143
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10087]
    representative:
      id: 10087
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.6681575610971358, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.03744135287212558, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8474129035883395, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.8923261477565545, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.208630428689979, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.065293793508504, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.3150287804780774, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.4168961595031969, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2550714510232373, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.0001016490283514, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7788934995445507, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2590480993026723, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.790198748730056, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0661411913934389, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4616809145845248, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.245478979836281, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7398179518455601, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.09265265900623315, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.14737282753608438, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3617573927244824, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 295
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4208138500745642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25313945333688637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3480296052568682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5115355104113213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3045914855170131, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5897269452873901, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9373755868045746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.015872332834976688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44889918633705583, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.48311435505136147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5670902458938152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8526994052800432, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4996945930405473, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7077678136492588, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.371300242308954, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3047064447301684, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8962577375330993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5230805472821626, enabled: true}
history:
  - [0, 0.21086995552248972, 0.002271110888016543, 0.02100567921290847, 0, 88, 4, 6, 20, 0]
  - [1, 0.6554820994566741, 0.012958537699796354, 0.07742864013807488, 0, 130, 5, 6, 20, 0]
  - [2, 10, 0.13921615980437396, 1.0083758789435653, 0, 295, 6, 6, 20, 0]
  - [3, 10, 0.40877267076327223, 1.3948693555367722, 0, 300, 4, 6, 20, 0]
  - [4, 10, 0.47305689528524597, 1.6702925067350933, 0, 400, 2, 6, 20, 0]
  - [5, 10, 0.4109486803996325, 1.3283976530299977, 0, 500, 2, 6, 20, 0]
  - [6, 10, 0.6766264017892979, 2.006245477032957, 0, 600, 4, 6, 20, 0]
  - [7, 10, 0.7884881721960961, 2.0906815567872976, 0, 700, 4, 6, 20, 0]
  - [8, 10, 0.864431713244892, 2.0545924002963925, 0, 825, 2, 6, 20, 0]
  - [9, 10, 1.3437746149532126, 2.2827858572121738, 0, 900, 4, 6, 20, 0]
  - [10, 10, 1.807176072704551, 2.8378541045670143, 0, 1000, 3, 6, 20.01, 0.01]
  - [11, 10, 1.4084835923002936, 2.588576865152979, 0, 1100, 4, 6, 20, 0]
  - [12, 10, 1.556762129011799, 2.835432102598069, 0, 1200, 11, 6, 20, 0]
  - [13, 10, 1.374422932380497, 2.4907823477343274, 0, 1300, 7, 6, 20, 0]
  - [14, 10, 1.523599210354136, 2.7549810055171693, 0, 1421, 6, 6, 20, 0]
  - [15, 10, 1.265792261033744, 2.6510394415775993, 0, 1500, 7, 6, 20, 0]
  - [16, 10, 1.207911689323124, 2.5453731405740316, 0, 1600, 6, 6, 20.01, 0.01]
  - [17, 10, 1.5141350915306941, 2.8037716871096663, 0, 1700, 6, 6, 20.01, 0.01]
  - [18, 10, 1.5485728690246998, 2.770185347719903, 0, 1800, 8, 6, 20, 0]
  - [19, 10, 1.680009339150655, 2.6546985403689187, 0, 1900, 5, 6, 20, 0]
  - [20, 10, 1.6869365960462819, 2.783572082543608, 0, 2000, 6, 6, 20, 0]
  - [21, 10, 1.8524714208304747, 2.936474442339104, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 1.6799719689946986, 2.710495717572803, 0, 2200, 6, 6, 20.01, 0.01]
  - [23, 10, 1.6945159157716705, 3.0344758664851716, 0, 2300, 6, 6, 20, 0]
  - [24, 10, 1.71251285820526, 2.757838314949037, 0, 2400, 6, 6, 20, 0]
  - [25, 10, 1.4020135872543975, 2.623847463570399, 0, 2500, 10, 6, 20, 0]
  - [26, 10, 2.242499121239224, 2.945247922972096, 0, 2600, 8, 6, 20.01, 0.01]
  - [27, 10, 0.956420954808485, 2.1518824619736314, 0, 2700, 6, 6, 20, 0]
  - [28, 10, 1.6716275986984803, 2.7116503022166754, 0, 2800, 5, 6, 20, 0]
  - [29, 10, 1.1362006865634404, 2.398902518001951, 0, 2900, 5, 6, 20, 0]
  - [30, 10, 1.492628536609515, 2.537908131390996, 0, 3000, 6, 6, 20, 0]
  - [31, 10, 1.0321438130601779, 2.430489478968704, 0, 3100, 7, 6, 20, 0]
  - [32, 10, 1.7231653695466285, 2.8736234944273553, 0, 3200, 7, 6, 20, 0]
  - [33, 10, 1.127526834990147, 2.608183577653809, 0, 3300, 3, 6, 20, 0]
  - [34, 10, 1.054702069790282, 2.2762125734628613, 0, 3400, 6, 6, 20, 0]
  - [35, 10, 1.35830759999485, 2.5173086453996594, 0, 3500, 6, 6, 20, 0]
  - [36, 10, 1.7063803345469024, 2.555799014860716, 0, 3600, 5, 6, 20, 0]
  - [37, 10, 1.5573768890827824, 2.6500007374931407, 0, 3700, 4, 6, 20, 0]
  - [38, 10, 1.343664445140358, 2.516169246463102, 0, 3800, 5, 6, 20, 0]
  - [39, 10, 1.9759370746237284, 3.323621701306741, 0, 3900, 6, 6, 20, 0]
  - [40, 10, 1.3003930853630783, 2.5742435114520816, 0, 4000, 5, 6, 20, 0]
  - [41, 10, 1.2807666782248048, 2.6883705540774803, 0, 4100, 5, 6, 20, 0]
  - [42, 10, 1.2669445343530705, 2.2625608958794463, 0, 4200, 3, 6, 20, 0]
  - [43, 10, 1.6574450998324017, 2.6331212934570414, 0, 4300, 6, 6, 20, 0]
  - [44, 10, 1.6340338614210919, 2.637460079882418, 0, 4400, 8, 6, 20, 0]
  - [45, 10, 1.3895126783257186, 2.2945402210532655, 0, 4500, 8, 6, 20, 0]
  - [46, 10, 2.165276725304806, 2.920124262726585, 0, 4600, 11, 6, 20, 0]
  - [47, 10, 1.7390074255647603, 2.6676578278485525, 0, 4700, 9, 6, 20, 0]
  - [48, 10, 1.8447755488007425, 2.62667573920092, 0, 4800, 13, 6, 20, 0]
  - [49, 10, 1.639008390056551, 2.620331913114949, 0, 4900, 11, 6, 20, 0]
  - [50, 10, 1.8754841631129993, 2.8421699141215147, 0, 5000, 11, 6, 20, 0]
  - [51, 10, 1.9879385201383364, 2.829694879335029, 0, 5100, 10, 6, 20, 0]
  - [52, 10, 1.8703673945733612, 2.8220602292705315, 0, 5200, 8, 6, 20, 0]
  - [53, 10, 1.867265411552597, 2.9145433908645475, 0, 5351, 9, 6, 20.01, 0.01]
  - [54, 10, 2.1312737824487966, 2.8285471260763226, 0, 5443, 9, 6, 20, 0]
  - [55, 10, 1.9420849985722728, 2.866474152680851, 0, 5528, 7, 6, 20, 0]
  - [56, 10, 1.9981362465663597, 2.9184554854339546, 0, 5600, 7, 6, 20, 0]
  - [57, 10, 2.0030769597466485, 2.734519355671167, 0, 5700, 7, 6, 20, 0]
  - [58, 10, 1.878788395928958, 2.592993251965141, 0, 5800, 7, 6, 20, 0]
  - [59, 10, 2.265812654032625, 3.1672571652066597, 0, 5900, 7, 6, 20, 0]
  - [60, 10, 1.9472087793161073, 2.6458244744135615, 0, 6000, 10, 6, 20, 0]
  - [61, 10, 1.967020875357127, 2.5681033029515397, 0, 6100, 10, 6, 20, 0]
  - [62, 10, 2.2213663122086498, 2.6509879049499725, 0, 6200, 7, 6, 20, 0]
  - [63, 10, 1.8099872600386417, 2.688094234826242, 0, 6300, 8, 6, 20.01, 0.01]
  - [64, 10, 1.9254321514402306, 2.5436004086593256, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 1.6807462220500904, 2.605332458886536, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 1.4461663600710575, 2.51890953511218, 0, 6600, 6, 6, 20, 0]
  - [67, 10, 1.8408768984533, 2.650726207498847, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 1.8412644991388487, 2.8367888972222883, 0, 6800, 8, 6, 20, 0]
  - [69, 10, 1.802137957028477, 2.997937446746342, 0, 6900, 11, 6, 20, 0]
  - [70, 10, 2.0503535967076383, 3.1279525572175473, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 1.5772594286001913, 2.736715283892441, 0, 7100, 7, 6, 20, 0]
  - [72, 10, 1.5014073636975231, 2.6005174001399296, 0, 7200, 11, 6, 20, 0]
  - [73, 10, 1.571905593073481, 2.553164429415139, 0, 7300, 11, 6, 20, 0]
  - [74, 10, 1.8811027817342392, 2.8940059970572833, 0, 7400, 11, 6, 20, 0]
  - [75, 10, 1.9809255391150213, 3.1302904382051913, 0, 7507, 7, 6, 20, 0]
  - [76, 10, 2.031957909410812, 3.019615702830557, 0, 7622, 7, 6, 20, 0]
  - [77, 10, 2.11456428416314, 3.2052240709412687, 0, 7710, 6, 6, 20, 0]
  - [78, 10, 1.9005590170368731, 2.8542620229161604, 0, 7811, 7, 6, 20.01, 0.01]
  - [79, 10, 1.5818365849253875, 2.6475499271977996, 0, 7911, 7, 6, 20, 0]
  - [80, 10, 1.4990215636578412, 2.4208617156919936, 0, 8013, 9, 6, 20, 0]
  - [81, 10, 1.8334193507874528, 2.751842634499107, 0, 8111, 11, 6, 20, 0]
  - [82, 10, 1.4386650184212735, 2.4750500712124364, 0, 8224, 12, 6, 20, 0]
  - [83, 10, 1.8503072127676492, 2.643310047164072, 0, 8308, 12, 6, 20, 0]
  - [84, 10, 2.365045042415586, 3.161728104684977, 0, 8409, 10, 6, 20.01, 0.01]
  - [85, 10, 1.9019609724026998, 2.9873786278598944, 0, 8503, 11, 6, 20.07, 0.07]
  - [86, 10, 1.7487420945968128, 2.6286151833055125, 0, 8600, 8, 6, 20.04, 0.02]
  - [87, 10, 1.4554088073561777, 2.628641765052523, 0, 8700, 8, 6, 20.06, 0.03]
  - [88, 10, 1.4080034134609765, 2.6785591665864232, 0, 8883, 7, 6, 20, 0]
  - [89, 10, 1.529648016357218, 2.6941379979517177, 0, 8900, 7, 6, 20, 0]
  - [90, 10, 1.5073671106757995, 2.7952257865934556, 0, 9000, 7, 6, 20, 0]
  - [91, 10, 2.008067265051001, 3.114364367165082, 0, 9100, 9, 6, 20, 0]
  - [92, 10, 1.8630488390632294, 2.973689529077834, 0, 9200, 8, 6, 20, 0]
  - [93, 10, 1.5409581128615297, 2.753219998495467, 0, 9300, 10, 6, 20, 0]
  - [94, 10, 1.5098099393924407, 2.7591168375270554, 0, 9400, 9, 6, 20, 0]
  - [95, 10, 1.5073608938172323, 2.750249549466699, 0, 9500, 9, 6, 20, 0]
  - [96, 10, 1.8206707982434998, 2.9201607932302216, 0, 9600, 9, 6, 20.01, 0.01]
  - [97, 10, 2.066940304599726, 3.1989116628990972, 0, 9700, 9, 6, 20, 0]
  - [98, 10, 2.0013573577994386, 3.2729468284770893, 0, 9800, 10, 6, 20, 0]
  - [99, 10, 2.0893395826766783, 3.1912432431461077, 0, 9900, 7, 6, 20, 0]
# checksum ea83c56b4b2b8e5a
