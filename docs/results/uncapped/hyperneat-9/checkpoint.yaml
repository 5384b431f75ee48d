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

rng: 10247005891407856360 17808124009839933049 7359550423913902093 1966020715561441694 11408346171832378488 18006060166633401122 10434924896086176393 6498328661917113746 13555975634985263600 11499326321402702674 4496496783302559585 7556543625059101721 6349082297298482309 5739037505375331963 3721257254790827120 7331997701339050973 5163895090093725758 7317383991805849896 3087212944250701406 6544956342535498864 904911445179106552 3834567263435023592 15018372895690028220 1344273785958824130 548535347883014548 7451409942540228831 3602860760191509567 9440807848826667601 14775365679871429284 15636394494627380400 7108729215346041392 12348326879442045973 16068031509658563407 4458898486999297223 14781601799710795011 6333713968700876785 158285126563185516 3237998692860369891 13093160022940826755 14577172936088884215 12658402078784352029 16526458769668281325 3551958693121724838 15392292924518642734 12998629114892209302 16578312744917177550 4537083629940659265 9530502954305815215 9394403275536766220 9963450828666473218 2662215747691876042 13380454906414602214 3506461257610106610 12435289287353701653 15888511774366878616 387405542981490548 10185642389766434432 716455566159461691 7232097822666256206 3623918322232102057 1715890588439851497 14195519039569510804 10496584930542551542 17081902927292927515 2651911147715266051 13610077255763515323 9096410420052142384 1227386943068709687 15151465989833948408 13654569468596261877 7176400435055947148 5467316888364333021 4714939819615748744 16078544481541116862 12112981792368873302 6667818777513089747 14233918017176752970 10701185063631412553 2277237663956756068 5451629419940540007 14986090411117102273 7169305511680116793 13049495898865597319 2678698017374128304 1714800826371045381 18133879964915266698 14816733931864895218 9149064931709789855 13961619215496294428 11257791134283627436 4471879523608560028 13020910980349679106 2673045463076039167 12508379870069952717 1617789145254034810 17291354681719183439 1613307017869539849 7609070032927151510 17555413354680347426 14340348759846995897 14515109982074012693 17855042466633729592 17707940224222536860 10190917123682811534 13012611602356954722 3126083427220944691 17416605816167956358 13517775692448110057 16350940634998114651 4517805639175207640 3833436650587184101 2722755557996876153 6546595650240363110 6002604043820770801 17445907237534111119 15116592091141052230 5468786295878434442 927764544592445879 17999147549923977347 7786415155425828251 317906390225758283 16830124287551371669 9412579249130300293 13320253607857746733 6515251382543300834 15694571367794674356 7773579703022210584 3809611991336533711 4074153483570869468 11781013705277223599 13676845539001221081 11400688564028704391 9733036313975968794 10232862560116450835 70316884212811778 9279786595336980389 2343879287872102266 16560201307838710836 10770389750174728145 4402095193343698929 9417538094823870730 10038534473736644109 17753541832579726854 17506629026252115253 16825339951134884224 774990116788945858 14030959165009975635 8782304747968745017 6129015879301961707 12855867769691353739 4591996529781741199 3187332583279324878 12629972852909497636 12009677902397962941 13645398997544156650 750468882987770975 1164430498638125827 3823140242374781159 3472841930805679928 15268962549729832895 9199682144772299419 16220980696268042438 10478171589120662048 9548043624756380776 2265413040164248870 13387763059965030768 8913605370259819010 13183258260184960324 17857200943162441447 13547258616684160245 810825011756859166 15115135120830977847 9854001139026724166 11151983750374191271 8110891845544209610 11028140788675598200 11144235543193836172 694288559084920755 16150020053862699251 2684260040144179658 3115287821157738386 15090150660927628804 16943553550436181928 7068058614890690454 16622375275110866112 12407799006121177765 12827863007123665138 12135408054588471580 1357993497826091390 14987804825997712943 1188796117132243354 9012114044019930148 11323214262757567863 3339583223245520611 15286646908701410140 15238066371914746442 5739245320699917806 12869718059800388282 3737115541069408996 10735631779248055184 6328599359828382443 15175167095420339894 15889978786607810159 7260729055480045755 17632287705681913874 10686003913364433701 1568940467286695709 17299154890818300118 237279733623064533 5788640050345014753 15658826256961730440 6679591468478543625 8197895127792111106 14656337746083052984 9784972568908159938 7010660766191066797 9836272977760071247 10441056493630866859 10511150705564749659 8823161913863404310 13452193095765468000 1614762533627931710 6117840524120547373 17376369015546236019 4743212459149491368 9270661839644139883 10827212741282358457 17385111468944442179 5014547301371204627 13630993219299149685 1079757665762408856 7267427013589859205 3693413008387495464 14211305713252199959 10669518835321938279 8411541414237298958 5776412118839367814 6953287712094497103 13163566633966791584 4198188878569753477 4286039969583313305 10952176360087157315 7611476517716416246 5336104668060552416 3254802401574590903 1393326008741829971 8559589560365757827 17273521694072439830 1172751433302671388 1716423110861468637 13457352008121157617 14240569188871353537 7247490986580561369 8425969219599236448 1588221222647471399 13650913806607849161 16458124559806991913 1241513970860684200 17777850405375195573 2700230549527114950 4256925785914250822 2364312993852307724 12135965544488550198 13894777806197062504 16782392123414137565 487554392247959082 16878036658910189380 4229153746943668194 14573773816053138939 12703434738701373947 1876836724386641985 4287464209260105683 16210093242896353161 14323513841603359981 13539373983403538411 9012763133742061477 12365083816664639151 10280084758990454246 11132191793601467601 3350965675543486020 9720921043793363512 2509950879153249843 18416942113236285634 9188214581508981517 18410131201126809102 8220262667896316588 14588991116527570135 13023828251625924292 15603908166305343687 13025579317100938729 6147744205661702730 1103786936832300630 2083176334463000761 3922476585343694935 7935355393290592651 1647140060650665234 4308045498294590041 16133587068139064757 14495350787445094870 6585778764642116347 5702654631225056711 13596598537354615884 10746923577104549289 3240331129218653389 3471083539513768969 3596878104415950049 8568062551990772751 8610126497766904215 2790294224924152482 8087265056746028893 8624647025232494359 499503946199581995 243
next_genome_id: 10100
next_species_id: 33
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 8, 12], [1, 11, 18], [2, 5, 2], [2, 6, 7], [2, 10, 16], [3, 5, 3], [3, 6, 8], [3, 7, 10], [4, 5, 4], [4, 6, 9], [4, 12, 20], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 5, 19], [12, 5, 21]]
  splits: [[0, 5, 9], [1, 5, 11], [1, 6, 8], [2, 5, 10], [3, 6, 7], [4, 5, 12]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1586718408126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.985864264988862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7685277952755784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9733927081537348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.775047002828119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42426895271073783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.325009882942927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.727754521944211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.093976344348689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6448539459868772, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0656493182466673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1846829942994423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3291494277638145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.693075881013588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.82105595552309, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9025105569559774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03494009334166681, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.291329232846176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.501480403401402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0276607878509999, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9573022002126963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.985864264988862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7254137383827286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.13710587325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.578288901299921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0188110112490694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2924274213433027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23519460717730278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.093976344348689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7098754564446177, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9573022002126963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8459102278447543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3291494277638145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.66457881141495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.783055073126488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7661350472096669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.692196335372049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6438775851116405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4368091977066944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7098754564446177, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9458294176158071, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8222874767162702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9858301151338452, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.200458685167371, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9155233872826845, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9748639344885894, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7261323997700465, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0605513857520323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4821939681939647, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.365228753823052, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.112606016427549, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8459102278447543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3291494277638145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.66457881141495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.82105595552309, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7661350472096669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.692196335372049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6556720731223056, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9500959714075465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.272342898066858, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5413779137772627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1846829942994423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9858301151338452, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.321652312111168, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8409407673282716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7247482447581872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7265914072024842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6920400692425983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2786896490496038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0276607878509999, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9573022002126963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1605879859160524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9719656730928925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.533413845573773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.675825480633157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4674318777617652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8162065837104449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2822308990353202, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1438008501840335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.272342898066858, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5413779137772627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.985864264988862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7685277952755784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9733927081537348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.775047002828119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.279593646375554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3066579093039419, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3199418964578085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.093976344348689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6448539459868772, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1586718408126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.985864264988862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1554097274122803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5385878782763553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.005257608164822, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42426895271073783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.325009882942927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.727754521944211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.651515392192442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6448539459868772, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6904703670396164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1794881537993607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3291494277638145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6655633262090945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1887156312550893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7661350472096669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.692196335372049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2248304722699194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3064662909716573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7343667171392251, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.700671661683024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8222874767162702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3291494277638145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.308920598469715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.82105595552309, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9025105569559774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09215301210529758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6920400692425983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9500959714075465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.272342898066858, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9819051670854345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2463440186111923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7685277952755784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9733927081537348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.775047002828119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8817467474741245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1399266498372933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6723495480002182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.093976344348689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7343667171392251, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21054070337182518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1605879859160524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9719656730928925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.533413845573773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.675825480633157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0188110112490694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7068573685360562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2822308990353202, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9971989129506953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1820021713608676, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26027662393806106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12461005996387053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07867139743108142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6986127641799824, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8409407673282716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9025105569559774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48879913360588556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8716343626452032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.728066681599608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6448539459868772, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0491423213879036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8459102278447543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3291494277638145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.66457881141495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.82105595552309, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0642011336225212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7034235082646427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2586458167712474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9500959714075465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.272342898066858, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9819051670854345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.924942768158672, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05263112520647728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.693075881013588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6938434815261925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9748639344885894, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7261323997700465, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17919383622560814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02925511574545303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7343667171392251, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3160700883224146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2368352447770002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20621342947954033, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.66457881141495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.82105595552309, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9025105569559774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9602802645957726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5912578750870838, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8542164509495085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.297564485758235, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0656493182466673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1605879859160524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0030933076429116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.739676001615414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.82105595552309, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7661350472096669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47411987780086917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2822308990353202, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1438008501840335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.242011739653352, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9819051670854345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.924942768158672, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05263112520647728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.350751057347184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6938434815261925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5305416273386798, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5616491878636153, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7224272203798461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.013217768593371, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7343667171392251, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6582622554768653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.289734226655244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2548127145961343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1698500097320452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3645798567995167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7070538617987717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7265914072024842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4696711025280262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0748768550959924, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4160642250082636, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9573022002126963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1605879859160524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9719656730928925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.533413845573773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.675825480633157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4674318777617652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8162065837104449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2822308990353202, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.44576497837163, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.010394281698962615, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38945003369514253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2368352447770002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7254137383827286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.13710587325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6063079312460922, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9025105569559774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1260155304631046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5912578750870838, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1553080514210112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4160642250082636, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3160700883224146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2368352447770002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05263112520647728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1698500097320452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6938434815261925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.551842332131758, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4742312704842513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5912578750870838, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0748768550959924, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7343667171392251, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5413779137772627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1846829942994423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3291494277638145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.736924701772286, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7868768142881977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9025105569559774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.692196335372049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2822308990353202, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.749973583789378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0276607878509999, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5596421694191336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9857330149979155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3291494277638145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.446942464740064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3645798567995167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9025105569559774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5357418488128038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5912578750870838, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0748768550959924, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1447077581492615, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9573022002126963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8459102278447543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7254137383827286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.533413845573773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.675825480633157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4674318777617652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8162065837104449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2822308990353202, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7513329671511066, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7098754564446177, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5413779137772627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7419152139982201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47349620091189626, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7503196604825524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7971969576197684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9025105569559774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48879913360588556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09220083144150282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0748768550959924, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0276607878509999, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0656493182466673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8459102278447543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1286235691684952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.66457881141495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6149503331926456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2923730337824433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7265914072024842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18642957578380126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4821939681939647, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.872838273491728, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7168384044247829, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1846829942994423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3291494277638145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1698500097320452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8409407673282716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9025105569559774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0009261607855149956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18163899381319898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0748768550959924, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4160642250082636, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9573022002126963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8459102278447543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.79097795024996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.13710587325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.768993167051371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4674318777617652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3583491170687636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23519460717730278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4368091977066944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7098754564446177, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5413779137772627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.45866510169133545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3291494277638145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.446942464740064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8409407673282716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9025105569559774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5357418488128038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2822308990353202, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.510182393365643, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0276607878509999, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9819051670854345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.924942768158672, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05263112520647728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0442345111184115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6938434815261925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0433287113275946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.031627779473946294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7224272203798461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6645262575512296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7343667171392251, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3160700883224146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2368352447770002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4368521674882215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3193207669989353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3645798567995167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9025105569559774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4742312704842513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5912578750870838, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4132746440529649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1881917326552864, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9819051670854345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.924942768158672, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.726887236218292, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.693075881013588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6938434815261925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0433287113275946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4742312704842513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7224272203798461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.013217768593371, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7343667171392251, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26027662393806106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12461005996387053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9719656730928925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.533413845573773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.675825480633157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06256411791800481, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.752828606718881, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2359085930251306, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.139917857141283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.272342898066858, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9819051670854345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1846829942994423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3291494277638145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.43362097078186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9155233872826845, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8494785792802346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5357418488128038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17919383622560814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1438008501840335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0276607878509999, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9819051670854345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1416500911881369, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2964554057453703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3292912501594105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9155233872826845, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.834141058622088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7261323997700465, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20439838910218489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.095173910387872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7343667171392251, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9893047156730825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5580068474052617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9858301151338452, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6226271983017067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.344796137074127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9025105569559774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7265914072024842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5258822130919432, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7738024102118943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5443035946672037, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5413779137772627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.924942768158672, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05263112520647728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.693075881013588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.167201163683354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6757211131296774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5357418488128038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7224272203798461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8214479545175906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7343667171392251, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5413779137772627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1846829942994423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3291494277638145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.748026419820014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0313288814107255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9025105569559774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5357418488128038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6006210779811694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9226378957653179, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9802731122570006, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1586718408126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.664777000445537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7685277952755784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30088703203914924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3645798567995167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0188110112490694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2924274213433027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23519460717730278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4368091977066944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7098754564446177, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5413779137772627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1846829942994423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7533453015849032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.13710587325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8409407673282716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0188110112490694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5357418488128038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23519460717730278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4368091977066944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9632399818904979, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6582622554768653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3089567022972063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0050457895494513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.693075881013588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.504428931505073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6727908140076091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7335429671552927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.306198697420509, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3420760873498807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.365228753823052, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6582622554768653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08452786813799376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0050457895494513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.693075881013588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.504428931505073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1996354538464074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7335429671552927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.306198697420509, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3420760873498807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.365228753823052, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6574355162809549, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.466835100386098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0773042469731062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.762831568850783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.540661062069614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6200080122340887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9051408390856657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.088031047479076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.79696846603123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.586589397417557, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0924820825742683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39833425859994814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0400361819359272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.871487270442413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.3868219065539655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047322153937618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5673270582371375, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6920400692425983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.129312112966946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.365228753823052, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6574355162809549, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3089567022972063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5700626857353226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.762831568850783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7493736435311844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6727908140076091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9051408390856657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.306198697420509, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.79696846603123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.586589397417557, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2661248818934563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39833425859994814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9719656730928925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2408307308141144, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.3868219065539655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1950365563364516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7573601118844504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.332593797786291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.269863804742261, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.365228753823052, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2841948552192626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39833425859994814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9272081241567455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.762831568850783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5588656453605543, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6200080122340887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9051408390856657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6920400692425983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6527815623474553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.365228753823052, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6582622554768653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39833425859994814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9272081241567455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.871487270442413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3928674724891073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3231471575648532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7335429671552927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6920400692425983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.547678361200137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2434222587509587, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7337831224348282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8822115287492927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2034288083400893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.762831568850783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6741641498355557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3415708378461093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1247732948144544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3658712727932163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.362677795474052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8692384238752688, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7288301882624777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0155678210874137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.053424185224951126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.871487270442413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.3868219065539655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3231471575648532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7335429671552927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5143197337973051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9573199619831163, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6602046263934611, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6582622554768653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39833425859994814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0400361819359272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.871487270442413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.3868219065539655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047322153937618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5673270582371375, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6920400692425983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.663805286071908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.365228753823052, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6574355162809549, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0894587845782095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9272081241567455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.762831568850783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.3868219065539655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1725227734726427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9051408390856657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.188693175965247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2512277974335104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.365228753823052, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6246045110294499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43380676691615727, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23302917822142338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.059834453963672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6741641498355557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5634034945616557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1247732948144544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3658712727932163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.362677795474052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6862679285746525, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6574355162809549, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.466835100386098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.354229436640311, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.762831568850783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8971515819233162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6200080122340887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5367639763520737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.188693175965247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.79696846603123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.586589397417557, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1094463425434324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39833425859994814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0050457895494513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.693075881013588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.504428931505073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6727908140076091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.34434795182874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1943848055308566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.501874149218095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.365228753823052, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6582622554768653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39833425859994814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0400361819359272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0412588667182834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.3868219065539655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047322153937618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5673270582371375, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6920400692425983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.129312112966946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.365228753823052, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2508181919930499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4085064061064184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.053424185224951126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6727577796526227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6741641498355557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3415708378461093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1247732948144544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3658712727932163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.362677795474052, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8692384238752688, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.09172945492412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39833425859994814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9719656730928925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1994416241159183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24304329732891738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1085484847279792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7335429671552927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6920400692425983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.37204293361937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.365228753823052, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1290903614561536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3089567022972063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9719656730928925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2408307308141144, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6751391035225573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6727908140076091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7335429671552927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6920400692425983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.974599127557818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.374659531225081, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4582783737332825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7557261222501892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5148152926892164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.871487270442413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8971515819233162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3231471575648532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7335429671552927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.188693175965247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2512277974335104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.365228753823052, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2508181919930499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39833425859994814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9719656730928925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.925114819953528, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.3868219065539655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3999604416456801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1247732948144544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6920400692425983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.501874149218095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2062545733379197, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6582622554768653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39833425859994814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0400361819359272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6294503961068396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.3868219065539655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.69554902569905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7459680383361365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6920400692425983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.129312112966946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.31574469253524, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6574355162809549, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.466835100386098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0773042469731062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.762831568850783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8971515819233162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6200080122340887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9051408390856657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.164119192819377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.79696846603123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.5915827604755703, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1094502622942337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8474193818454312, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.250549381594652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6742054143469405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6973417424722101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4437081531852392, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.650828876212666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.188693175965247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.79696846603123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6549808828250421, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9658109391803174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.466835100386098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.250549381594652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9733927081537348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8971515819233162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6160756507221103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.650828876212666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5837663161146671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.496288159771065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6549808828250421, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1094502622942337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.775508422184107, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.812463674385551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9922413316676166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9012633905942887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2909891944593173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.88324313860254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2865098627281917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.79696846603123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.212278530775776, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1094502622942337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8474193818454312, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.250549381594652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6742054143469405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7876520848985029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2333395295777896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7858809491711394, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.188693175965247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.384965543843729, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2978379289181448, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1094502622942337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9787552535501773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.812463674385551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1807957299050718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6655170935166732, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8831168773406557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9521676290812522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2865098627281917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.79696846603123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.212278530775776, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1094502622942337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.466835100386098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.812463674385551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9733927081537348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8971515819233162, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6160756507221103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9521676290812522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.058190546880731, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.496288159771065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.667217175144172, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47872755344471285, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8474193818454312, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.550774745125762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6742054143469405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4301007354065232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8831168773406557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8416602890170624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.188693175965247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.757112300417981, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8707557167857718, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1094502622942337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8474193818454312, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.250549381594652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6742054143469405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6973417424722101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4437081531852392, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.650828876212666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.188693175965247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6473105176333735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6549808828250421, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1094502622942337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4124403495820188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.250549381594652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1807957299050718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6973417424722101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.253589593061608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8416602890170624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.188693175965247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.232274981146267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0646728106980738, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1094502622942337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4124403495820188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.550774745125762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1807957299050718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7319885057572835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.067434105589397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8416602890170624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.188693175965247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.757112300417981, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.237209941543358, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1094502622942337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.775508422184107, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.812463674385551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6742054143469405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7876520848985029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.010412634175256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.650828876212666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.188693175965247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8976173634320266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6549808828250421, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1094502622942337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.775508422184107, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.858219290180342, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1807957299050718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7876520848985029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8831168773406557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9997178025034172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2865098627281917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.79696846603123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5609001504828, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1094502622942337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.466835100386098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.550774745125762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1807957299050718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7876520848985029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6160756507221103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7095916454825253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1461723944683833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.496288159771065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7726635623866465, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1094502622942337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8505051405526867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.812463674385551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6363850219551771, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8246527649258605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8831168773406557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17617962031830037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2865098627281917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.79696846603123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.212278530775776, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.358751096942835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5644251340276982, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.152114337759088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.027577160381648147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7876520848985029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8831168773406557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9521676290812522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.188693175965247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.757112300417981, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.421647791695984, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.494258905038522, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4124403495820188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.550774745125762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1807957299050718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7876520848985029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5216894891955604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.191863883373445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.188693175965247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.757112300417981, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.237209941543358, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1094502622942337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.466835100386098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.812463674385551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9733927081537348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7876520848985029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.19506089880073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9521676290812522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5837663161146671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.331793855433481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.237209941543358, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1094502622942337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8474193818454312, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991743865978923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1199717600147894, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07113971332749025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.836865277342614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2571034627203737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2491862543787178, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.79696846603123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6549808828250421, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1094502622942337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8474193818454312, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.319237663620178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6742054143469405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4126727905808871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4437081531852392, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3891083826940842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.188693175965247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.79696846603123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3862964264541887, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1094502622942337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.418611989787667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.081871392321394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2092733605710833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6973417424722101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5776978081828497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9521676290812522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.188693175965247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.79696846603123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2084478897066346, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.431136552987755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9191170958120807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.550774745125762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1807957299050718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6973417424722101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.457415087811879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8145642731317064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.188693175965247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.757112300417981, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6549808828250421, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1094502622942337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.775508422184107, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.021991293203545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7931451935270044, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6973417424722101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8831168773406557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7338129360989194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2852497046774223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.79696846603123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.212278530775776, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.821028268269512, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8474193818454312, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.250549381594652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9733927081537348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6973417424722101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6160756507221103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9521676290812522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5837663161146671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.227176335214192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6549808828250421, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1094502622942337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4124403495820188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.550774745125762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1807957299050718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7876520848985029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8831168773406557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8416602890170624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1296642787590014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.757112300417981, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.237209941543358, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.999565690599579, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39833425859994814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9719656730928925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.491530389391729, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.67647528678366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5835351322188034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7335429671552927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2728428153970834, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2512277974335104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.365228753823052, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6582622554768653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39833425859994814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9201508695789776, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2018222442007898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.67647528678366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5835351322188034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7335429671552927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.250331599210136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2512277974335104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.365228753823052, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6582622554768653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39833425859994814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9719656730928925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.812674516413145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.67647528678366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5835351322188034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7335429671552927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.250331599210136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2512277974335104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6550984581524224, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6582622554768653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39833425859994814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2603284514009345, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.101767741213646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.67647528678366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8338847889392205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.06690255356251, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.250331599210136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0550232453763273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.365228753823052, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6582622554768653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39833425859994814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1255683694675342, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.88946206704192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.67647528678366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5835351322188034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7335429671552927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7865054959884358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7433643066353386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.365228753823052, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.920344555814314, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39833425859994814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9719656730928925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.061804274554938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.226705499073163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5835351322188034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7335429671552927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.250331599210136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2512277974335104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7691239332107207, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6597708817765588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39833425859994814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9719656730928925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.871487270442413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.67647528678366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5835351322188034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7335429671552927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.250331599210136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6263862185905804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.365228753823052, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3780498477674903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39833425859994814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2712522442499179, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.871487270442413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.67647528678366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.392891494914351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34058900310367024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.250331599210136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2512277974335104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.365228753823052, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6582622554768653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39833425859994814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9719656730928925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3007044462267303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.67647528678366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5835351322188034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5319031051792713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.250331599210136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2512277974335104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.365228753823052, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9440628515973575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39833425859994814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9719656730928925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.871487270442413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.67647528678366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5835351322188034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7335429671552927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.250331599210136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2512277974335104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1018997984398, enabled: true}
species:
  - id: 0
    best_fitness: 17.417412073454727
    last_improved: 81
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10050, 10052, 10054, 10062, 10072, 10083, 10084, 10086, 10097]
    representative:
      id: 9901
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.5413779137772627, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.1846829942994423, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.3291494277638145, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.693075881013588, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.8409407673282716, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9025105569559774, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.48879913360588556, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5486441250113213, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.0748768550959924, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.0276607878509999, enabled: true}
  - id: 29
    best_fitness: 10.425863623340629
    last_improved: 96
    created: 94
    members: [10035, 10046, 10047, 10048, 10049, 10051, 10053, 10055, 10057, 10058, 10059, 10060, 10061, 10063, 10064, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10098, 10099]
    representative:
      id: 9982
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.6582622554768653, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.39833425859994814, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9719656730928925, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.871487270442413, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -4.3868219065539655, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.3231471575648532, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.7335429671552927, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.6920400692425983, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.2512277974335104, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.993291947727452, enabled: true}
  - id: 31
    best_fitness: 7.635946322310519
    last_improved: 99
    created: 97
    members: [10045, 10056, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10085, 10087, 10088, 10089]
    representative:
      id: 9960
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.1094502622942337, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.466835100386098, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.812463674385551, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.2931864260875217, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.7283413648550061, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.6160756507221103, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.9521676290812522, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.5837663161146671, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3815633394620719, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.237209941543358, enabled: true}
champion:
  fitness: 17.417412073454727
  generation: 81
  genome:
    id: 8125
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1586718408126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.985864264988862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7685277952755784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9733927081537348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.775047002828119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42426895271073783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.325009882942927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.727754521944211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.093976344348689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6448539459868772, enabled: true}
history:
  - [0, 3.2314691372212336, 0.058344467393688045, 0.37578152431954226, 0, 79, 1, 6, 10, 0]
  - [1, 6.980281987620666, 0.2380252637388664, 0.9185379015605282, 0, 146, 1, 6, 10, 0]
  - [2, 9.997941673956857, 0.9790742048747955, 2.107238590020208, 0, 204, 1, 6, 10.01, 0.01]
  - [3, 10.227626925345918, 1.400663685938164, 2.598093010833951, 0, 369, 1, 6, 10, 0]
  - [4, 10.227626925345918, 1.379761764180428, 2.092908996749679, 0, 400, 1, 6, 10, 0]
  - [5, 10.227626925345918, 1.799683003232275, 2.4512427517825173, 0, 500, 1, 6, 10, 0]
  - [6, 10.227626925345918, 1.7952823293544924, 2.309462925444987, 0, 600, 1, 6, 10, 0]
  - [7, 10.227626925345918, 2.171984714998741, 2.8993018786565012, 0, 700, 1, 6, 10, 0]
  - [8, 11.275760473434145, 1.9805449910563158, 2.4599973587942117, 0, 892, 1, 6, 10, 0]
  - [9, 11.275760473434145, 1.7346077850127009, 2.616040391569243, 0, 900, 1, 6, 10, 0]
  - [10, 12.819978472246953, 1.9488134757626598, 2.5616479405411687, 0, 1025, 1, 6, 10, 0]
  - [11, 12.819978472246953, 2.7031174786130383, 3.1511267998448185, 0, 1100, 1, 6, 10, 0]
  - [12, 12.819978472246953, 2.053483643443424, 2.9821417842964784, 0, 1200, 1, 6, 10, 0]
  - [13, 12.819978472246953, 1.9294259695929847, 2.3417232765475053, 0, 1300, 1, 6, 10, 0]
  - [14, 12.819978472246953, 2.020735767417352, 2.647112797303358, 0, 1400, 1, 6, 10.01, 0.01]
  - [15, 12.819978472246953, 2.2731920428454155, 2.7550374190699642, 0, 1500, 1, 6, 10, 0]
  - [16, 12.819978472246953, 1.7981457027193957, 2.644823195522895, 0, 1600, 2, 6, 10, 0]
  - [17, 12.819978472246953, 1.8250617368596673, 2.3473828090850994, 0, 1700, 2, 6, 10, 0]
  - [18, 12.819978472246953, 2.1634694389119087, 2.8860828018658995, 0, 1800, 3, 6, 10.01, 0.01]
  - [19, 12.819978472246953, 1.912196786901391, 2.1881113947813176, 0, 1900, 2, 6, 9.98, 0]
  - [20, 12.819978472246953, 2.2530840450379657, 2.564574515194466, 0, 2000, 2, 6, 10.01, 0.01]
  - [21, 12.819978472246953, 2.6788053031447117, 2.9037760974319835, 0, 2100, 1, 6, 10, 0]
  - [22, 12.819978472246953, 2.5621477825383803, 2.931674512508503, 0, 2200, 2, 6, 10, 0]
  - [23, 12.819978472246953, 2.6482446355061575, 2.5785296659508603, 0, 2300, 1, 6, 10, 0]
  - [24, 12.819978472246953, 2.0934133919094093, 2.2927155760147446, 0, 2400, 2, 6, 10.01, 0.01]
  - [25, 12.819978472246953, 2.488205326448705, 2.511482828101516, 0, 2500, 2, 6, 10, 0]
  - [26, 12.819978472246953, 1.9261031887416333, 2.388875689921659, 0, 2600, 2, 6, 10, 0]
  - [27, 12.819978472246953, 2.220541071010193, 2.773805108711728, 0, 2700, 2, 6, 10, 0]
  - [28, 13.664920422802771, 2.8843429137790775, 3.131593606406656, 0, 2847, 2, 6, 10, 0]
  - [29, 13.664920422802771, 2.81921083226904, 3.597746203131091, 0, 2900, 2, 6, 10, 0]
  - [30, 13.664920422802771, 2.8089732214662964, 3.585374121608678, 0, 3000, 3, 6, 10, 0]
  - [31, 15.189551260683931, 2.3069110775770967, 3.532876050635421, 0, 3139, 3, 6, 10, 0]
  - [32, 15.189551260683931, 2.4669654068372084, 3.412009004690578, 0, 3242, 3, 6, 10, 0]
  - [33, 15.189551260683931, 2.3335951313956262, 3.2534804600358633, 0, 3326, 2, 6, 10, 0]
  - [34, 15.189551260683931, 2.2190869203884818, 2.993009224926878, 0, 3400, 3, 6, 10, 0]
  - [35, 15.189551260683931, 2.729987992137671, 3.4225200981661246, 0, 3500, 4, 6, 10, 0]
  - [36, 15.189551260683931, 2.7035516398764132, 3.3631181989609504, 0, 3600, 3, 6, 10, 0]
  - [37, 15.189551260683931, 2.1399522756796, 3.288135752282959, 0, 3700, 4, 6, 10, 0]
  - [38, 15.480469868402277, 2.7933477177385067, 4.601817258140292, 0, 3832, 3, 6, 10, 0]
  - [39, 15.79682603024094, 2.715671104800062, 4.093548625436551, 0, 3948, 2, 6, 10, 0]
  - [40, 15.79682603024094, 2.481205523768362, 3.6062010479676894, 0, 4031, 2, 6, 10, 0]
  - [41, 15.79682603024094, 2.4839771023736814, 3.3843099659919638, 0, 4139, 3, 6, 10, 0]
  - [42, 15.79682603024094, 1.779401205229961, 2.701385196306139, 0, 4200, 3, 6, 10, 0]
  - [43, 15.79682603024094, 3.15230155587612, 3.2676402671121223, 0, 4300, 2, 6, 10, 0]
  - [44, 15.79682603024094, 2.6869281937697864, 3.262074331698803, 0, 4400, 2, 6, 10, 0]
  - [45, 15.816225899351647, 3.2219708554032915, 3.761799589479554, 0, 4538, 3, 6, 10, 0]
  - [46, 15.816225899351647, 2.8020341501337174, 3.9305011653002313, 0, 4600, 3, 6, 10, 0]
  - [47, 15.816225899351647, 2.5644476059080343, 3.4226273636482123, 0, 4700, 3, 6, 10, 0]
  - [48, 15.816225899351647, 2.199359097853129, 3.104892200529313, 0, 4800, 4, 6, 10, 0]
  - [49, 15.816225899351647, 3.1821548098537336, 3.5902134762395352, 0, 4900, 4, 6, 10, 0]
  - [50, 15.816225899351647, 3.1163575484293635, 3.3637015768106235, 0, 5000, 3, 6, 10, 0]
  - [51, 15.816225899351647, 2.6392763207563523, 3.3149556716485087, 0, 5100, 4, 6, 10, 0]
  - [52, 15.816225899351647, 2.5605360025120927, 3.303727198022977, 0, 5200, 3, 6, 10.01, 0.01]
  - [53, 15.816225899351647, 2.808538114833927, 3.5750275988815536, 0, 5300, 3, 6, 10.09, 0.08]
  - [54, 15.816225899351647, 3.3601025271398584, 3.542498723536509, 0, 5400, 4, 6, 10.02, 0.07]
  - [55, 15.816225899351647, 2.3931449762428523, 4.063688136804174, 0, 5550, 4, 6, 10.18, 0.11]
  - [56, 15.816225899351647, 2.3547174065520133, 3.527683692002912, 0, 5600, 2, 6, 10.57, 0.32]
  - [57, 15.816225899351647, 2.775652296333582, 3.884961974136904, 0, 5700, 2, 6, 10.94, 0.51]
  - [58, 15.816225899351647, 2.850048045087182, 3.9780023817925287, 0, 5800, 2, 6, 10.82, 0.43]
  - [59, 15.816225899351647, 2.622566689106057, 3.8841036093285237, 0, 5900, 2, 6, 10.92, 0.46]
  - [60, 15.816225899351647, 3.3014606360130596, 3.950973721443802, 0, 6000, 2, 6, 11.42, 0.71]
  - [61, 15.816225899351647, 2.9761582751632734, 4.091724595806341, 0, 6100, 2, 6, 10.98, 0.49]
  - [62, 15.816225899351647, 3.008386584510492, 3.7770670762904763, 0, 6200, 2, 6, 10.94, 0.47]
  - [63, 15.816225899351647, 2.748842790529638, 3.6268927488150924, 0, 6300, 2, 6, 11.16, 0.58]
  - [64, 15.816225899351647, 2.5704043038789934, 3.4072970020922124, 0, 6400, 2, 6, 11.02, 0.51]
  - [65, 15.816225899351647, 2.7519080972150824, 3.459654692136651, 0, 6500, 2, 6, 11.14, 0.57]
  - [66, 15.816225899351647, 2.819192496440611, 3.670458985612462, 0, 6600, 2, 6, 11.04, 0.52]
  - [67, 15.816225899351647, 2.9375330821081223, 3.8333784998496956, 0, 6700, 2, 6, 11.2, 0.6]
  - [68, 15.816225899351647, 3.2582312102941846, 4.190800426564666, 0, 6800, 2, 6, 11.1, 0.55]
  - [69, 15.816225899351647, 3.1347671208332444, 4.002426658292913, 0, 6900, 3, 6, 11.46, 0.73]
  - [70, 15.816225899351647, 2.8565513269086176, 3.5119956240602797, 0, 7000, 3, 6, 11.74, 0.87]
  - [71, 15.816225899351647, 3.5029697569444984, 3.806382116752227, 0, 7100, 3, 6, 11.52, 0.76]
  - [72, 15.816225899351647, 3.554526080991621, 3.956438343008411, 0, 7200, 3, 6, 11.24, 0.62]
  - [73, 15.816225899351647, 2.9767335027899526, 3.8159789656026333, 0, 7300, 3, 6, 11, 0.5]
  - [74, 15.816225899351647, 3.6972659288908307, 4.109905944410569, 0, 7400, 4, 6, 11.38, 0.69]
  - [75, 15.98558950563088, 2.821029780779426, 4.233095935354763, 0, 7538, 3, 6, 11.22, 0.61]
  - [76, 15.98558950563088, 3.251841887129136, 4.349236778379565, 0, 7600, 3, 6, 10.56, 0.28]
  - [77, 15.98558950563088, 2.560197174784351, 3.367164841445237, 0, 7700, 2, 6, 10.72, 0.36]
  - [78, 16.064674545002507, 2.539726014352138, 3.464734073054346, 0, 7841, 1, 6, 10, 0]
  - [79, 16.064674545002507, 2.6889886657546653, 3.456131670388746, 0, 7900, 1, 6, 10, 0]
  - [80, 16.064674545002507, 2.677021262337223, 3.370779601780953, 0, 8000, 1, 6, 10, 0]
  - [81, 17.417412073454727, 2.596880568072771, 3.3959868826740505, 0, 8125, 2, 6, 10, 0]
  - [82, 17.417412073454727, 2.5214070785068254, 3.2889352953053073, 0, 8200, 1, 6, 10, 0]
  - [83, 17.417412073454727, 3.0159086443007026, 3.30713312962289, 0, 8300, 1, 6, 10, 0]
  - [84, 17.417412073454727, 2.9078003766182574, 3.464687668749719, 0, 8400, 1, 6, 10.01, 0.01]
  - [85, 17.417412073454727, 2.5621416633302023, 2.911993573844, 0, 8500, 1, 6, 10, 0]
  - [86, 17.417412073454727, 2.8942017981997963, 3.5871354631996253, 0, 8600, 2, 6, 10, 0]
  - [87, 17.417412073454727, 2.7238512770796577, 3.4903213958924213, 0, 8700, 1, 6, 10, 0]
  - [88, 17.417412073454727, 2.514751161575143, 3.3672830043702304, 0, 8800, 1, 6, 10, 0]
  - [89, 17.417412073454727, 1.6879384663552812, 2.808978619317601, 0, 8900, 2, 6, 10, 0]
  - [90, 17.417412073454727, 2.3387105548584946, 3.1545132724641656, 0, 9000, 1, 6, 10, 0]
  - [91, 17.417412073454727, 1.9997366492282753, 3.0052478372479854, 0, 9100, 1, 6, 10, 0]
  - [92, 17.417412073454727, 2.2670794615177057, 3.3812964681161866, 0, 9200, 2, 6, 10, 0]
  - [93, 17.417412073454727, 2.4022127458221556, 3.334419536945969, 0, 9300, 3, 6, 10, 0]
  - [94, 17.417412073454727, 1.8820958630178497, 2.679412455138773, 0, 9400, 3, 6, 10, 0]
  - [95, 17.417412073454727, 2.265935400467551, 2.905401192455237, 0, 9500, 2, 6, 10, 0]
  - [96, 17.417412073454727, 2.3170840237062245, 2.729441540440654, 0, 9600, 3, 6, 10, 0]
  - [97, 17.417412073454727, 2.3515437060858697, 3.240299386347896, 0, 9700, 3, 6, 10, 0]
  - [98, 17.417412073454727, 2.802587249365951, 3.383927482753761, 0, 9800, 4, 6, 10, 0]
  - [99, 17.417412073454727, 2.384905459976594, 3.3265025645924484, 0, 9900, 4, 6, 10, 0]
# checksum ba7d8c6bd3a7a5d0
