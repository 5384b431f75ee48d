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

rng: 17456535936157599226 9981753455789946744 2242168025184272363 17663039334292163000 16332526324733656337 17533959552999330709 612206641915370250 18039041572674793108 2866572644222564331 3924014337008229178 4701828596003262359 6788981401346561050 2773805983285737515 11013068259325814281 2652499660091871944 14181689413020336828 9096004181219933127 3295227080740394852 9988078131111843480 8281346840984390039 17195508658024636722 16167370479250277516 10644576969360291935 11517103825680105043 399119190569827744 17462312420927550409 16892726338046186065 3700178530370576648 1158843988488862743 15892809430013103142 2752662644688469665 5877853370577084225 3251753368674384358 14501456594849734977 685992505738435305 353332852317973208 4027643128211466081 7873395390210541914 3323773413234177955 2276446923230505079 4053044353724983228 17074771282611839997 7289466602526776147 11823174421246908688 4955865523066094039 16371826706627700361 16655327210826977650 17783866424362061671 5993742702895127021 1633262040574558995 9727801312218306431 10792325068096564613 16076177289107801935 9651274396693830260 10975413701636963271 13030812601903461420 8453956163741400690 14074450626241032863 15290070833606146260 11521440414834828653 9049683355129566780 14738098283238841587 10373416157821392698 2471916170109824456 2499502216380759117 1917577125400738662 10183422542619362594 13533511363349662765 16268804476197143594 1596915845745617027 11241347882743831345 4542095440189298638 13570277367691335682 17754397240491927999 5936418329434796935 11238751178175122916 11073834072344784675 4971079329085539473 10243675968819650008 753053406523503490 9734160407145013523 1394201544103645601 9963219738248480287 4833360265126310146 3356952281993765288 15042900061071098377 41992120040419068 18040801551316264534 15790642719793245413 7758253141892342905 12699809708804682600 10211694927527873816 7519892592014659840 13398204201710839632 15887656809685742541 7672734233483290817 14699914559770666696 13051766483157797436 9545743887812714068 12212560040512595089 5810979801242713183 3758835193035628645 13773383752608077362 7949260874042402625 4992773486755052146 8796753846010455255 11158717797144063406 8574427994849514481 16962524501445752159 9859483865179818287 2745307240302836144 1633008676367658729 16817547451260430872 10599779125666878418 540374673036205823 9216142454438800169 9005430510195410371 406433963341067178 6058205350318926685 1446969904713651969 10457067516837653427 2530187547761372762 1149981645467307910 8811242228910130939 18408651328919108165 3853423146964840427 9693346739418528670 866800751884248109 16830998585613179052 5571568246933681002 13575391710340352149 4223014143439993426 15404292886103791601 16155496464501798783 10433831926282218285 4636686797716360876 11224888399601395814 18273262908451606719 11669270583844734996 2226274556818415024 14180423041021328426 606148334139459215 7999159499098065457 9152603505538537870 16386055285739734696 14916691750266517089 1753000630714410375 13099271174432516614 6394927626649103688 9102893068404057728 13030854201687377768 18089039261364487550 17029065361356534110 7153531205505251292 13487885053772809027 16266945382646624065 2159941767230541769 5967588944856097224 5363945660213675725 10238041762745284339 11199254159938477907 536293541560986199 8035904474454741006 9509765401023427903 11190856854691249857 10918124535813335274 6491468685225219632 3505834630076836791 1880325270240143959 17442117801425376561 12377938773930024551 8868854452984531865 9904943812106001766 17174592076381299997 2309630236710192463 13233383204983801231 9443334705094830158 3222854664450166123 10305967446256992062 5904154589809318584 5095943613586157941 1934026833141363072 15385398627718685524 8213350282631631265 15704457905448601618 1808009640195569953 18050938734951667390 16269290672571992461 13427882494156951616 16934949556780570842 12683114465774265101 6109446459556626388 16371453699730356480 8040934177630041170 1972958484941247728 12418754975008138565 12188086759737187961 16546970427673356005 11139077309584360708 5372710576719234372 11853528531650295393 5000554193151757223 15343452030132716968 10004539258071865435 9724671652719376607 16894229259580003051 8910673066026828119 11931475748800638639 2582161650262399706 16105778343005715329 8628924523343164397 17602293611906553439 5799506771901742029 4461787991327551256 17640512474453133679 14389148847988170981 823938907628014160 10398170285269582020 18004247490758422172 1303900440489797625 5504120795864464116 3193386564110714727 14736238591817057604 8940649574113963517 4919165356219498564 539799137450325137 14639081150252900505 5541137159251753195 9596819430617845327 3380230623440292631 11413381605069595981 11232335814516501759 15461811363502513200 10723974219744306178 16757781616621117515 3371140679996690835 8135182708032617162 11696438927946156468 10165008486491831528 10440481093676647871 10441214789739401357 1666000731179815621 4249230445383010569 3098076400576278768 7311663410271182121 17328190626349433881 3320110273500695777 16789774152583189951 18408252128272898056 3406180629236830374 7362539248819588625 4675275268909265964 1066077753964565620 5123342448569018220 14178408096725633651 6046949188793543511 9761690657055088695 5905208555078260252 6089937260139580280 896102995004074937 12771863335593172131 16738768218043680658 16050165192220692916 9722921502548751644 9438839141751322839 3959912477591858532 7556583054218927755 3404374789946684292 14997717075246095367 7159777501202567927 18023833330593993072 12418412506245330928 10904044315240709892 13771870907340494597 3230746519018153593 921120982042949126 3999847757896995732 1101120311274381212 2909769099994914005 15944896417145263231 15341154269957270248 6487078498597425736 18131659000259114222 17055306763984950768 12455699573487015840 12565565830475069908 8496332918557616491 7313087176422499085 14753476400537101623 1096889305748808341 11634606010951027363 3964927982125254332 10347662191744887742 3656253118469101028 5581857944741032577 652929387206105985 7763638376349803125 7370402926108185174 1230797209936357034 14139520424364628221 2395091809267228381 2423838920242373592 10465613218368655944 744471164925997381 18244115368029053499 8710432228315999337 4863490830007461163 14422286693770164908 5373298784577249815 4119845669505303621 15173130789612218672 11700132762883509692 167
next_genome_id: 10100
next_species_id: 162
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 10, 22], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [4, 13, 28], [9, 6, 21], [10, 7, 23], [11, 8, 25], [12, 8, 27], [13, 7, 29]]
  splits: [[1, 6, 9], [3, 7, 10], [3, 8, 12], [4, 7, 13], [4, 8, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7262609916778586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4220479210810425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9939185330581853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3077816655823136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6246257839644094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243002056200105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5876172984493993, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.576368838591484, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5430109281022992, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13268108525756536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6727247153705521, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7847436020433807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1030212387584695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.146404962713889, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4695555671715468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7011820599402143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19621134505363996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4325408980098673, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5357317932832995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.647333791430794, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.058703257907036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.557547296008071, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4521814840461184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.794843442861243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.933565285844895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9546131163564681, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7855829938272585, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.282477546210859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35540058369614225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6727247153705521, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7847436020433807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6287682742187877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.091699535893848, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4695555671715468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4559310593120323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19621134505363996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4325408980098673, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.647333791430794, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0064139333810986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.8453336173220776, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3226406634758834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7040638486027297, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.933565285844895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6296602557745374, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7855829938272585, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.282477546210859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4220479210810425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7847436020433807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6287682742187877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6386536218700622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7728093997151468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1870156464377226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.927129800127676, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4247750207952618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1558430256319274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0064139333810986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4973615315683775, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3226406634758834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37809280005494483, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4880973728549168, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.576368838591484, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5430109281022992, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35540058369614225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6727247153705521, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7847436020433807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8546132752931186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.146404962713889, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4695555671715468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7011820599402143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7068864388763123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4325408980098673, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9513038770112558, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.058703257907036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.755015293975242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.262084058337149, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7618751321972892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6296602557745374, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.592895643152565, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.770343301660195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4220479210810425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6188853925212425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1030212387584695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.146404962713889, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6246257839644094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.743176037324612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8981977949576943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4325408980098673, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2129531102015071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1558430256319274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0064139333810986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.755015293975242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3226406634758834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.420197673539156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.933565285844895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4880973728549168, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.576368838591484, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5430109281022992, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4220479210810425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8748821769741649, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7847436020433807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9137802258825243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.146404962713889, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4695555671715468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7011820599402143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19621134505363996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32369504217920486, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4247750207952618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1558430256319274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.26441638116297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.755015293975242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5381835497748284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.563335063593, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.548483051587633, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4880973728549168, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.752663882874365, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7262609916778586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4220479210810425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2622719196561267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5951291269447878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.071322918185779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6246257839644094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2655151716215265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49309905334903675, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5876172984493993, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6575529705852583, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9613337289966194, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3914902850381243, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.282477546210859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4220479210810425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7847436020433807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6287682742187877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.146404962713889, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6246257839644094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.743176037324612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6842160321477317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.053412285019533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5155113683795791, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4059825039757197, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.7187916117738355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3226406634758834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.563335063593, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4880973728549168, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7305155590781789, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.282477546210859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4220479210810425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6727247153705521, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7847436020433807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1030212387584695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.146404962713889, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1159928317302086, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.501089675555006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19621134505363996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4325408980098673, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0281985562459597, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0064139333810986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.755015293975242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4521814840461184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.933565285844895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6296602557745374, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.576368838591484, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6660850235829769, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3254328477168469, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3993666607853228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11302142800434645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46148928828914787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22274040481985047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7160804528400293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.003338760067889357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31129104798740803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.773428329583999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5447804752391018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32559146661819105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3561177876367054, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5585342502219177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4004044623009162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.622287262045965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3874984704586788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2871729573849836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0229390099228444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.006958431061256931, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.689006029436965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33805439905449913, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.066096036504179, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6478500896704755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8566516257702252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4193468157920168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6495858298843447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36398284884619336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31129104798740803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.773428329583999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5899831030426853, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32559146661819105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3561177876367054, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5585342502219177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4983091530230755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.622287262045965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07049775062270289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2871729573849836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1797158988688259, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.006958431061256931, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.055646720966680885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.024806407596069335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3993666607853228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.620079768430665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2851048083145795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0005382598267498762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7160804528400293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36542810493759637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31129104798740803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6867045953935293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5447804752391018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32559146661819105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3561177876367054, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5585342502219177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19204475531570697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4674491874499527, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07049775062270289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6043951427400571, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3724713485272053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.006958431061256931, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6660850235829769, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3254328477168469, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9671404532543346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.354180424789502, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46148928828914787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3997749461558923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7160804528400293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4217770000272285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31129104798740803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.773428329583999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5447804752391018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32559146661819105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3561177876367054, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5426855423317372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2930581119809537, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.622287262045965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4746541796536692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2871729573849836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0229390099228444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.006958431061256931, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6660850235829769, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07813897179463569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3993666607853228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11090970318137848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32231097208723347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21421466006435538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7337401167279451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.003338760067889357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31129104798740803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.896527825857477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5447804752391018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32559146661819105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.223239992962686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5585342502219177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07324284326921826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.622287262045965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16620169233813264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4298851568261717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1599598871210743, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3591974076463598, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6544627440996145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.024806407596069335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3993666607853228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11090970318137848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8566516257702252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0005382598267498762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7337401167279451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19415585741298425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31129104798740803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6867045953935293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4586392479847938, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32559146661819105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3561177876367054, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5585342502219177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4004044623009162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1413601619795969, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07049775062270289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5424572559370643, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0229390099228444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3591974076463598, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0983782559656966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0504786668927593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3993666607853228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.285353082805272, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46148928828914787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05686894168054052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7160804528400293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3030482948797301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7074685093168956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.067834671484795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4686605485035652, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32559146661819105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3561177876367054, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5585342502219177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8267745806476592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.622287262045965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07049775062270289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4298851568261717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0229390099228444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.373956730413867, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7052933006601322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3254328477168469, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.957385678642212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5954246154398628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3255935431935713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05686894168054052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2394234227679892, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1116166224377562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31129104798740803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6514173985314753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5447804752391018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5179699153154258, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3561177876367054, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.811427846180704, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39816874442412376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.622287262045965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3874984704586788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2871729573849836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0229390099228444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.006958431061256931, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0672332741980326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.022562795761917998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3935134538582787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6048329958455443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0239099337559585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6094333339618063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8026978339271515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4996136943378877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23169726042632494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4970389476271206, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.435108851082554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2915276845488777, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7142536288020652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6693591549351423, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2568145600934137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6543036998010408, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13668317430246324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.025716814065053606, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.279294683591952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3974879721358852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3472449971063567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3935134538582787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6048329958455443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0239099337559585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6094333339618063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6532287077243446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4996136943378877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23169726042632494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6353315147037075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.435108851082554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08260251500529997, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.164104745071943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6693591549351423, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2568145600934137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1484756057258199, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34425391022856705, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2727519230251816, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0350085461400518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3776316788085952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33410919663480965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.022562795761917998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3935134538582787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6048329958455443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10460773646992894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6094333339618063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1650117385295182, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4996136943378877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23169726042632494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6530594826351547, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.435108851082554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8368076648670574, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7142536288020652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1710023160102454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2568145600934137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5048746555290684, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13668317430246324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.025716814065053606, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04843727468411396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07437486247700553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.022562795761917998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3935134538582787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1345132266526805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0239099337559585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6094333339618063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7380130339832756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4996136943378877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23169726042632494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4369796621837, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.435108851082554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2915276845488777, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7142536288020652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6693591549351423, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2568145600934137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6543036998010408, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08258344324429731, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.025716814065053606, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.042009874914833545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0672332741980326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.022562795761917998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6691881752805837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8621509241874783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0239099337559585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6094333339618063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8026978339271515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5908657163862705, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23169726042632494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1672531351967605, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.435108851082554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8368076648670574, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7142536288020652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6693591549351423, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2568145600934137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6543036998010408, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3429450231252146, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8570943059135081, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5450738045958727, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2292360469738375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.022562795761917998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3935134538582787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6048329958455443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0239099337559585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6094333339618063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8026978339271515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7056132090010578, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23169726042632494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0190537709149439, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.435108851082554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8368076648670574, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7142536288020652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9789309408368188, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.226407067710233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4410790182016757, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13668317430246324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.025716814065053606, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2292360469738375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.022562795761917998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3935134538582787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.789694139262443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0239099337559585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38783885523220896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8026978339271515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4996136943378877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2171011899124975, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0190537709149439, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3402134814682363, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8368076648670574, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6687246828887687, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7095823530389973, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2884334261445156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9438862715966228, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3429916019664965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.025716814065053606, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4135234143802956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0672332741980326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.022562795761917998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3935134538582787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6048329958455443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0527656590781362, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6094333339618063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.131096278359558, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4996136943378877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23169726042632494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4970389476271206, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.435108851082554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2915276845488777, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7142536288020652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6693591549351423, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2568145600934137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6543036998010408, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13668317430246324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2661258566610155, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3776316788085952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2513542497480272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.022562795761917998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3935134538582787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6048329958455443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0239099337559585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6980599615915152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4492660111732605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4996136943378877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.809593940668345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4615612357258856, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.435108851082554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8368076648670574, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7142536288020652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6693591549351423, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4897269165455707, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4410790182016757, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13668317430246324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.025716814065053606, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5699989896659766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6785602492720151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9866777435528531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4658601830767395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2779443475512357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5700355442763573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8881519870874957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2506703757937374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30744011798834203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.930896464210016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5036244408823416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.604846700503928, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5004687631944142, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9272448217923132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.38551585974863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1437040108263012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.02553569070887063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9440809774992438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46275168737870537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33568923191573025, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5699989896659766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6785602492720151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6976301654954067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4658601830767395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2779443475512357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5700355442763573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5388431380241467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2506703757937374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42651495445908083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9817413307313887, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5036244408823416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.604846700503928, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5004687631944142, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9272448217923132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8506775994106093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3699331701994457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5287180580325429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9440809774992438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12164749000406544, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33568923191573025, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5699989896659766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6785602492720151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9866777435528531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4658601830767395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15545145059849597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5700355442763573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6536036389201918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2506703757937374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30744011798834203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3662530770207264, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5036244408823416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.604846700503928, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5210531606204267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9272448217923132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7187613219381603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3312659869882912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3723798836439618, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9440809774992438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46275168737870537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33568923191573025, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1334415771298219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6785602492720151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9866777435528531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4658601830767395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5286788273052394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5700355442763573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5388431380241467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2506703757937374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30744011798834203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.930896464210016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5036244408823416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.604846700503928, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18116301072653807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9272448217923132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8403847675553219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3699331701994457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.02553569070887063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9440809774992438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9629703875038946, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8544534064967748, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.021929091787260546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6785602492720151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9866777435528531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4658601830767395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2779443475512357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24109455785034078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04381045944976181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2506703757937374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7270041486050292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6293194890547904, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5036244408823416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.604846700503928, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2555601212597094, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9272448217923132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7187613219381603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3699331701994457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.02553569070887063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9440809774992438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46275168737870537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33568923191573025, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5699989896659766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6785602492720151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9866777435528531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4658601830767395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2779443475512357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8587642216803385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5388431380241467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2506703757937374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.56262955685798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.930896464210016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5036244408823416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.28516553254658106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1925910179054053, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9272448217923132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7056770989279586, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.318983621035287, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.02553569070887063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9440809774992438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46275168737870537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33568923191573025, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.060961525167731234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.413782632761647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9866777435528531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4658601830767395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2779443475512357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5708356129141007, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5388431380241467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.433607120075018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4350114596318462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.930896464210016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5036244408823416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.604846700503928, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5004687631944142, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9272448217923132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7342587256980915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3699331701994457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.02553569070887063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.619286943403977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4871992779089872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21094840825220562, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0631079522692786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1372624124464377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9866777435528531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4658601830767395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2779443475512357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5700355442763573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4876213239025264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.639515621448658, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4353089027628696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.930896464210016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5036244408823416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14486941675963988, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5004687631944142, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9272448217923132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.885576219225036, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1113227434283415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5740742932619572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9440809774992438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46275168737870537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33568923191573025, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5699989896659766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6785602492720151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9866777435528531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4658601830767395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2779443475512357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5700355442763573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5388431380241467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.267598984299077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.015690001633400952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.930896464210016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5036244408823416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.604846700503928, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5004687631944142, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9272448217923132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7187613219381603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.099207775727696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.661122595452891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9440809774992438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46275168737870537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.360833603025711, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5699989896659766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04546709129066617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7841541135904788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4658601830767395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2779443475512357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5700355442763573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5388431380241467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2506703757937374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30744011798834203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.930896464210016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0719263313964638, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.604846700503928, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5004687631944142, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5859630383775005, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7187613219381603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.932691130679923, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.02553569070887063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9440809774992438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46275168737870537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33568923191573025, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5699989896659766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7702939132253774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9866777435528531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.095130747349691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2779443475512357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5700355442763573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7949710360839457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5669531626738231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30744011798834203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.930896464210016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5036244408823416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.604846700503928, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5004687631944142, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9272448217923132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0716862294711396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3699331701994457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.02553569070887063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9440809774992438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46275168737870537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33568923191573025, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.013858512335144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.001766181461222871, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9822088110925418, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3077816655823136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8313827135921685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2988298045123974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6744032866459895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6394613789265393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6514763836475777, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9455551866575715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1904618160824971, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1705297979003095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4913374901929848, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.013858512335144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5754934541539117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9822088110925418, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6379152542322335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4157634360877194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6763049912076948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.148664502715071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7225458833666161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6926802047369282, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2877805141564205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7639969828025628, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4727755189545315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.8040091075993336, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8023873053022947, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.327042182518449, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2752151308298776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6945815881741253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36701830725769713, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8661224246168229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.012454976843344123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1207276911134785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8631439523596685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4137017628494446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7441793846101907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2944857668552334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6050492362426851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8787110650041141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14188913588353097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01540028142776606, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2454645848433219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.763942639533766, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8661224246168229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.045718812011275464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4202095684223477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8631439523596685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4137017628494446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7441793846101907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7379494731490672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3554974257301793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6050492362426851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8787110650041141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.6388238552017844, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14188913588353097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8962284910988287, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01540028142776606, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8661224246168229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.012454976843344123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1207276911134785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5332574195201343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4137017628494446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7441793846101907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2944857668552334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.684073946991792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6121138554708825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.615735101363787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8787110650041141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.44700488975887676, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14188913588353097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.987194534599807, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01540028142776606, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8661224246168229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.012454976843344123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3178775193406573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.212244690824708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3375078304754963, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7441793846101907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.642340514863455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8026102428123716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.324460057775195, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5160966040744036, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9794561707378469, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.427519472544657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14188913588353097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2979188148990857, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0718542116659084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.020164046071693427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1207276911134785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2771460842743625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.277080124341515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7441793846101907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1863999144345376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25361756745435454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.397490818315753, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3742083202175233, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8787110650041141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.051787026823976845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7806138500625497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1279711099410834, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9573340456890993, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1829078315442834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4493405998382918, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6109347413994618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4202095684223477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2771460842743625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4137017628494446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7441793846101907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5703611452786865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25361756745435454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8090234134033806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7167567876141399, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8787110650041141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.8227195328244337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8100072691404612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5633331177033476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8295677899944616, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1928004806356054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5009266074111025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3793873059798765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23170569645080058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1000110708417683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8692932152610395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3508510546652791, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.134013618566005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1863999144345376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5344643675583249, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6940944574973866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5761091531682354, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9927839572219119, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2763529354432805, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5113780496967211, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.111724470562999, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2851739289192173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8295677899944616, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9322803367993001, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1676756199809777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.012454976843344123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1207276911134785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0990767639994057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07443362757262223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3744246775132245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2944857668552334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7974992530498746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24502172148421428, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.24387192567699, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32139087182620285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.104585707684431, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6830711719151372, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01540028142776606, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9573340456890993, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9067879799890903, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8742831097345236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1620639318507518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8522046682400974, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.967168610935092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5502022460569829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.359152909423382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1863999144345376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25361756745435454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1333457488234995, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.397490818315753, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9927839572219119, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7167567876141399, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8443955892767836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8100072691404612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8425149871187552, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1928004806356054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1965642930545584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8742831097345236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.020164046071693427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7943771497159733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2771460842743625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1729690388507368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.134013618566005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1863999144345376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25361756745435454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2549452650942197, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8234844165140673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.397490818315753, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.034959572733137156, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.250309093762453, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8443955892767836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.353083115705144, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.051787026823976845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7806138500625497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7168064684675, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10616417328331806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.564944954857667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.012454976843344123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9658917187021636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8631439523596685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4137017628494446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161230798362088, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2944857668552334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20130506799033554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6050492362426851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8787110650041141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.8227195328244337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5930328203450639, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01540028142776606, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2454645848433219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8931348778660566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5466653128483594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.012454976843344123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1656257511066754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0279560775640348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09571993503947868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.098069232939822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7379494731490672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1927976307573307, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6355442432418712, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5160966040744036, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6558807490307186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.8227195328244337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14188913588353097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1498529875338206, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.017147054737569264, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1928004806356054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8383100723587464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3793873059798765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.020164046071693427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7943771497159733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8692932152610395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4137017628494446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.134013618566005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4816721026018635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.20862943952475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6940944574973866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9927839572219119, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1237506274208316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2149407564628625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2851739289192173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8295677899944616, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15434919322684626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6013365754549667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.012454976843344123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1656257511066754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0279560775640348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4137017628494446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.161300696872476, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2944857668552334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1346683027614841, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6050492362426851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9794561707378469, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9235906396990563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5337610487990126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8745232992854934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.058402929259721376, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8661224246168229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.012454976843344123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.746647036146044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8631439523596685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4137017628494446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7441793846101907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6554126782975385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8663938995623679, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.190474065425269, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6050492362426851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8787110650041141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14188913588353097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01540028142776606, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2454645848433219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.083773981696658, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9614904323090958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.012454976843344123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1207276911134785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8631439523596685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4137017628494446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4365993606210241, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4033966066794277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.023172740233811606, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6050492362426851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13045615572480385, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8787110650041141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14188913588353097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.161162352107557, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01540028142776606, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5887637171259559, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8661224246168229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.012454976843344123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.270214527153912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8631439523596685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4137017628494446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7441793846101907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2944857668552334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22048467940517003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7737067492211345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6050492362426851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8787110650041141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14188913588353097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3946077004813335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01540028142776606, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1928004806356054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2256612970726923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4487386726793332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4508231366897925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3961717764173676, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2771460842743625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8518844778675745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9523164853291122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8814894901170629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3627196311739761, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.41756607646267024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.176568185400443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.941879263539726, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.625183786397582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8443955892767836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16802076571875024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2851739289192173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5803373180551934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9148350653082334, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1928004806356054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2256612970726923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8742831097345236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.020164046071693427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.743724709437606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2771460842743625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5502022460569829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9523164853291122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8814894901170629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3627196311739761, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25931685362154533, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6675991790107438, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8794258158329264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8030679073591132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8443955892767836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16802076571875024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2851739289192173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5803373180551934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8953620753639461, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1928004806356054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8320472840795783, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.64367727020381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.792474039062977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7943771497159733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29575174339438315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5502022460569829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9523164853291122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8814894901170629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3627196311739761, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.41756607646267024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6675991790107438, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7590115780349613, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8279024511524686, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7064844091642033, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6471145965062843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1359918544359061, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2851739289192173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.1936544399106075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9148350653082334, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1928004806356054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.540291768080125, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8742831097345236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9295586454025795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7943771497159733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47286064252765947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5502022460569829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9523164853291122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8814894901170629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3627196311739761, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.41756607646267024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6675991790107438, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.941879263539726, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8279024511524686, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8443955892767836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16802076571875024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2851739289192173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5803373180551934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9148350653082334, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1928004806356054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2256612970726923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8742831097345236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1810390689936857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7943771497159733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46481385997760727, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5502022460569829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9523164853291122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8814894901170629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3627196311739761, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.41756607646267024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6675991790107438, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.941879263539726, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5587456860655744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8443955892767836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16802076571875024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40269290283903403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5803373180551934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9474112491104776, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1928004806356054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2256612970726923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8742831097345236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46093153991120883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0755403187677706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2771460842743625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9256405271752186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8322047962836913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8814894901170629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4578790776472946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.41756607646267024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6675991790107438, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.941879263539726, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8279024511524686, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8443955892767836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16802076571875024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7733334689225687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.546944033584665, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9148350653082334, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2603192560946448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16040808408187957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.270720015477778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.053448920931998434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7199208364681453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6749971227969427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1164112866573648, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.750565578818083, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2499857891622057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6930920288433164, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3772771824974765, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2854031400188486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.683361900262683, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9979911965286483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19855818505335238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5329654457206268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.270720015477778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.053448920931998434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6401403057211392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5816236464758955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7947811150984418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.0724834743199056, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.104272562795259, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.504862578968819, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2499857891622057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4096077687945152, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.642323797536508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2854031400188486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3126362696881722, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6394757269266602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5705918017443308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5266296943643488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9454652102196093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12889104602748916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7199208364681453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.070235586685152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6749971227969427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.104272562795259, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2499857891622057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7651188018659134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.312406794503553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2854031400188486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.928954511627405, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6394757269266602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5329654457206268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.270720015477778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.017679115492726646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10444472411828531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.949725473665473, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6749971227969427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.104272562795259, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3989893334387814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5797733830255574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.642323797536508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2854031400188486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.77252482417724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08825233040460212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5329654457206268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.270720015477778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.053448920931998434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7199208364681453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.54801991791507, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.104272562795259, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26733162395742727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7602559853391123, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.388939933464857, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2281514159307103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2854031400188486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.829968967768344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6394757269266602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0859153144336835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39686020693671664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0650333692566147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14468614256908396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7199208364681453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6749971227969427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.104272562795259, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2499857891622057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4883381291050117, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.692696547761133, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2854031400188486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6394757269266602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4137279837016584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04963186425168897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.270720015477778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3434756446722246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7199208364681453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9829663843975984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6749971227969427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0363312189098655, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1880826822262755, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2499857891622057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.642323797536508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0328610231051836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2854031400188486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6921769737605025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1103893760749146, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.635442195059624, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6394757269266602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07630934717288784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5329654457206268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.270720015477778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.053448920931998434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1779530421030064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6749971227969427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8878333475421702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3375700972827628, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1349927635839097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.504839631799588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.642323797536508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.129557062345244, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2854031400188486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0449809205289329, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8019999187388769, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1266419879273074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4695431936947196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.053448920931998434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7199208364681453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8524158010817806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6749971227969427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.104272562795259, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2499857891622057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.41587661115274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2854031400188486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7895015047691551, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6394757269266602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3264346039876143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5329654457206268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.270720015477778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.053448920931998434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7199208364681453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.696682019277332, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.104272562795259, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.124981017662477, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.642323797536508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7381422872810444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2854031400188486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6394757269266602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5136172035120727, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5329654457206268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.270720015477778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.053448920931998434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7199208364681453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09289861544857506, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6749971227969427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.104272562795259, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2499857891622057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.642323797536508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6054531144841768, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2854031400188486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6394757269266602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.46803660464700814, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5329654457206268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.270720015477778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.053448920931998434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.558522452679066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4010320449197198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.480298900801461, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.104272562795259, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2499857891622057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16872446068324942, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.642323797536508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4103380800431056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2854031400188486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9061870432776642, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37479015719159814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5990292945440278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5329654457206268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2067557716819097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4554247836834641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7199208364681453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2010181770955275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6749971227969427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.104272562795259, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23427142329124162, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2499857891622057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.642323797536508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2854031400188486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8238375208704616, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9889373073918817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5329654457206268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9867919028946404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.053448920931998434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7199208364681453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.306362004086952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6749971227969427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.104272562795259, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2499857891622057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7858910410132307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1341524433280195, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2854031400188486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0017385605682627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6394757269266602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2017481059501962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.270720015477778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.053448920931998434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7199208364681453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.644532748392955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22499620828152217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0889677626557193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.104272562795259, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2499857891622057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.642323797536508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9949642990982983, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2854031400188486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0073213649324486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8188710925707579, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6394757269266602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5329654457206268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2115618907881194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.053448920931998434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7199208364681453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6749971227969427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.104272562795259, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2499857891622057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.642323797536508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2854031400188486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.404898775618332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06167370392476296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3841004046155838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4320548462540232, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5437399895290138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4220281314142422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6136093959846771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.514088453812688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6077415772989506, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4214787422237922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.404898775618332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26110330114203717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1405493170498029, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9746992132001995, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.338090942682128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4045475347865156, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4220281314142422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.860672400305206, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.560460803709294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3201371648369467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9174296395786689, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3491258824909855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4214787422237922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4170053715051665, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7736745463942754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5800867831182068, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06167370392476296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2851012567255875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4320548462540232, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6689766697566537, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4220281314142422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6136093959846771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.514088453812688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6077415772989506, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4214787422237922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6563633996180854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0637262575247948, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18815496441561788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3841004046155838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.712315446208945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5437399895290138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4220281314142422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6136093959846771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.514088453812688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.197630256736826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4214787422237922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1363283618428365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.928000274991625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.404898775618332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5054378867945164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3841004046155838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.973036373131003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9331500200926695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3273828711215263, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6865210892999474, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.514088453812688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6077415772989506, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16270994858294574, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9233738787912328, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4064633906791753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1887679035992065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.414933933190648, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.717580017358079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26110330114203717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6904011546162363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.459572316347732, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0574704989202859, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.338090942682128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.19754959032024688, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6136093959846771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.560460803709294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.593961289990352, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4842753125845898, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1377668341082345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4214787422237922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4170053715051665, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5004624273949988, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9950984769082423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.782926671869392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5054378867945164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3841004046155838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.268251842237504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.338090942682128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9331500200926695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.29655381486902743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.860672400305206, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.560460803709294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.197630256736826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4551218374773254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.489754204189402, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4528586272760109, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.013858512335144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5754934541539117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03408475339140349, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5592955572590794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3077816655823136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5730762969137255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.774436979355636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.735752186578404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.463062071592946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.580518777655554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.37352404758609487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7813095912427486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.171313590275848, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.640345922808742, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4296061584371105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3571784210046522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9588767409155001, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1705297979003095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36701830725769713, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.013858512335144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5754934541539117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.027877438056613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5592955572590794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1572529180672504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7331641849200614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.735752186578404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.463062071592946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7652558404531336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.242328204383396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.171313590275848, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.640345922808742, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.137643576252064, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9104093099004223, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6794028518080641, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1705297979003095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0011214209706307265, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.013858512335144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5754934541539117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.027877438056613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5592955572590794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3077816655823136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6763049912076948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.527698461218735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.735752186578404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.463062071592946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.242328204383396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.171313590275848, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.640345922808742, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4296061584371105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9104093099004223, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9588767409155001, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1705297979003095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2825744709282324, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.013858512335144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5754934541539117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6147482529000496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5592955572590794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.963163951263759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.558838695987124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6763049912076948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.735752186578404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.463062071592946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3775553997814269, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.242328204383396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.171313590275848, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.640345922808742, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03429623953927374, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.661249359654891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9588767409155001, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1705297979003095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36701830725769713, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.013858512335144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5754934541539117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7723927967155184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5592955572590794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3077816655823136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0129609780923055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.16034191609045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.735752186578404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.463062071592946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7048329952492693, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.04865968684838497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.242328204383396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8473370298496812, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.640345922808742, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4296061584371105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9104093099004223, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.566369283601721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1705297979003095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36701830725769713, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.013858512335144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6030869682646376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.027877438056613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7944645644421642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3077816655823136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6090219311972969, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.735752186578404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.603279959986371, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.242328204383396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.171313590275848, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.640345922808742, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4296061584371105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6364343341767786, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9588767409155001, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1705297979003095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36701830725769713, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.013858512335144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2528620938823751, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.027877438056613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.069560897127109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3077816655823136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6763049912076948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6298804780896377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.735752186578404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.961953367110794, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.242328204383396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.171313590275848, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.640345922808742, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4133834290165139, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9104093099004223, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9588767409155001, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1705297979003095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36701830725769713, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.287562043819598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5754934541539117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1739606515785681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4134729124716443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.316742567866779, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6763049912076948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7244127268870173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.735752186578404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.463062071592946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.242328204383396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9339818385531422, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.640345922808742, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6439535475420226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.649063170610649, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9588767409155001, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1705297979003095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36701830725769713, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.013858512335144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25031952424667525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.027877438056613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1630282528134037, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3077816655823136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6763049912076948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.071019041094861, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.735752186578404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.463062071592946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.242328204383396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.33691473396522786, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.640345922808742, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2676758763277519, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9104093099004223, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9588767409155001, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1705297979003095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36701830725769713, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.013858512335144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9194922230091127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.027877438056613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5592955572590794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3077816655823136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6763049912076948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7621434198871871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.463062071592946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.869508535722862, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.242328204383396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.171313590275848, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.826763228377038, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4296061584371105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9104093099004223, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.699252341204191, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1705297979003095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36701830725769713, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4165735798802706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0988153295209213, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9055179097956286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9556594688025568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5872213054511257, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6763049912076948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.017405155562835506, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.50642301265987, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.242328204383396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.171313590275848, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.640345922808742, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4296061584371105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9104093099004223, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.771815226820706, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1705297979003095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36701830725769713, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.013858512335144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5754934541539117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.027877438056613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5592955572590794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3077816655823136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9141939002902904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.735752186578404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.463062071592946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45190236784417104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.242328204383396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2537464700289844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.640345922808742, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4296061584371105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9104093099004223, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9737532455550764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1705297979003095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2648543608146188, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5718675897802994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5754934541539117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.027877438056613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5592955572590794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.661574166476453, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4925080671011186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.735752186578404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.463062071592946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2746199675788616, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42861667680421445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.640345922808742, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4296061584371105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9104093099004223, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9588767409155001, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1892584165348687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36701830725769713, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.013858512335144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6181654015055521, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.027877438056613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6356369699914028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3077816655823136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6763049912076948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.463062071592946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.242328204383396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.171313590275848, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.640345922808742, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4296061584371105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9104093099004223, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9588767409155001, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.771873268700954, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36701830725769713, enabled: true}
species:
  - id: 94
    best_fitness: 10
    last_improved: 78
    created: 56
    members: [10001, 10002, 10009]
    representative:
      id: 9907
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.3528117031738924, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.35540058369614225, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6727247153705521, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6668388413104634, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.501100033404259, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.8144862510420223, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.136364608908516, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.7011820599402143, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.19621134505363996, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.8499724308479388, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.647333791430794, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0325642269774846, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.1471194591639913, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.25773220501169114, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.530543180883842, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7236866509644737, enabled: true}
  - id: 119
    best_fitness: 9.574069364840282
    last_improved: 96
    created: 72
    members: [10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017]
    representative:
      id: 9966
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.03826455823784858, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.799329521325651, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.3993666607853228, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.22776481424561068, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.48717712424738163, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.15275159770316898, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9887260069768562, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.681401160617287, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.7493881261633608, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.5690115161673486, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.2475263438931754, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8129945015305817, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.3561177876367054, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.5163296935191704, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.4004044623009162, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9842657690259334, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.271334094293616, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4996629571818732, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.849182928542342, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5926668651924789, enabled: true}
  - id: 128
    best_fitness: 10
    last_improved: 94
    created: 78
    members: [10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026]
    representative:
      id: 9929
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1395881634498428, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.022527416781150333, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.0672332741980326, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.022562795761917998, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.7232777001844644, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.383852599140387, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5187730174650105, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6094333339618063, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.7251368547539223, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5602607596367497, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.21327197509864393, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.7683247976734313, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.6240454987595707, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.38295256864049854, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7142536288020652, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.6693591549351423, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.651973837993152, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.6543036998010408, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.13668317430246324, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.025716814065053606, enabled: true}
  - id: 147
    best_fitness: 8.375803246125079
    last_improved: 92
    created: 91
    members: [10027, 10028, 10029, 10031, 10032, 10034, 10035, 10036, 10037]
    representative:
      id: 9933
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5699989896659766, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.09908955339559222, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6018413382188067, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2324616978678218, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.021788864310855176, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8971949042789454, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5495705775914516, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.7111616609738562, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.006682877548436106, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8371588958458261, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6866405467261376, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.10171364474663895, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8578623173459381, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.6373063507699932, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.9595485242836346, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2742053018779367, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7908247877271247, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6274228712439596, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.196143952238167, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6787620214239389, enabled: true}
  - id: 150
    best_fitness: 6.70475215927934
    last_improved: 97
    created: 96
    members: [10000, 10003, 10005, 10006, 10007, 10008, 10038, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079]
    representative:
      id: 9902
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.6456246912381056, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6138518839195782, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.341095900033272, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.3077816655823136, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.1543371774097102, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.504090307067074, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5868879863687697, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3877788398032742, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.3127924380592296, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.576368838591484, enabled: true}
  - id: 151
    best_fitness: 10
    last_improved: 98
    created: 97
    members: [10040, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10058, 10059, 10060, 10061, 10062]
    representative:
      id: 9979
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1928004806356054, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0504358624237575, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.8742831097345236, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.020164046071693427, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.7943771497159733, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2771460842743625, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5200196712677101, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.134013618566005, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.24390604731126664, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.25361756745435454, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6940944574973866, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.397490818315753, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9927839572219119, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.250309093762453, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8856655862790002, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.603249967675635, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2851739289192173, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8295677899944616, enabled: true}
  - id: 153
    best_fitness: 5.78335598785797
    last_improved: 98
    created: 98
    members: [10057]
    representative:
      id: 9974
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1928004806356054, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.2256612970726923, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.8742831097345236, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.020164046071693427, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.7943771497159733, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2771460842743625, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5502022460569829, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9523164853291122, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8814894901170629, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3627196311739761, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.41756607646267024, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6675991790107438, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.941879263539726, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8279024511524686, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8443955892767836, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.16802076571875024, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2851739289192173, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.5803373180551934, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9148350653082334, enabled: true}
  - id: 154
    best_fitness: 6.70475215927934
    last_improved: 99
    created: 98
    members: [10081, 10082, 10083, 10091]
    representative:
      id: 9936
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.6394757269266602, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5329654457206268, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.270720015477778, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.053448920931998434, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.7199208364681453, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.6749971227969427, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.104272562795259, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.2499857891622057, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.642323797536508, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2854031400188486, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 155
    best_fitness: 4.061742989264755
    last_improved: 98
    created: 98
    members: [10080, 10084, 10085]
    representative:
      id: 9998
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.404898775618332, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.26110330114203717, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5365023524805933, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.9652651315196263, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4220281314142422, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3761091401358534, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.560460803709294, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.4214787422237922, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 157
    best_fitness: 2.335683590154022
    last_improved: 99
    created: 99
    members: [10039, 10086, 10087, 10088, 10089, 10090, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9939
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.013858512335144, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5754934541539117, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.027877438056613, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.5592955572590794, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.3077816655823136, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.6763049912076948, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.735752186578404, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.463062071592946, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.242328204383396, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.171313590275848, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -4.640345922808742, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4296061584371105, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9104093099004223, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.9588767409155001, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.1705297979003095, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.36701830725769713, enabled: true}
  - id: 159
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10004]
    representative:
      id: 10004
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.5430109281022992, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.35540058369614225, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6727247153705521, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7847436020433807, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.8546132752931186, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.146404962713889, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.4695555671715468, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.7011820599402143, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7068864388763123, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.4325408980098673, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9513038770112558, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.058703257907036, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.755015293975242, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.262084058337149, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7618751321972892, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6296602557745374, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.592895643152565, enabled: true}
  - id: 160
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10030, 10033]
    representative:
      id: 10030
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1334415771298219, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6785602492720151, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9866777435528531, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.4658601830767395, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5286788273052394, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5700355442763573, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5388431380241467, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.2506703757937374, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.30744011798834203, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.930896464210016, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.5036244408823416, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.604846700503928, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.18116301072653807, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9272448217923132, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8403847675553219, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.3699331701994457, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.02553569070887063, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.9440809774992438, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9629703875038946, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.8544534064967748, enabled: true}
  - id: 161
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10041]
    representative:
      id: 10041
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.2454645848433219, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.763942639533766, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.8661224246168229, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.045718812011275464, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.4202095684223477, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.8631439523596685, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4137017628494446, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.7441793846101907, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.7379494731490672, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.3554974257301793, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6050492362426851, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.8787110650041141, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.6388238552017844, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.14188913588353097, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8962284910988287, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.01540028142776606, enabled: true}
champion:
  fitness: 10
  generation: 10
  genome:
    id: 1031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7749966862034787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.131267595835749, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4070040174052556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0502875615417744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2805355116567779, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11180021929613315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7889882630526959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0623649346533615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8644853885150265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6617451491658901, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.386946517744826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8593590629557836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4992069945974063, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5403284917010958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.296994035639222, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8024809273749817, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.728781507588475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16532587829162207, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7615282250047488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.187714649153535, enabled: true}
history:
  - [0, 2.0396937035001557, 0.030998973840117416, 0.22774136910950238, 0, 92, 3, 6, 20, 0]
  - [1, 5.828788597569289, 0.1648084945412562, 0.818535106350177, 0, 155, 3, 6, 20, 0]
  - [2, 5.828788597569289, 0.06907776032913905, 0.5880029600607739, 0, 200, 6, 6, 20, 0]
  - [3, 5.916634589479432, 0.2063325830932131, 0.9545689358656936, 0, 328, 6, 6, 20, 0]
  - [4, 5.916634589479432, 0.2871963128707871, 0.9319138362023058, 0, 400, 8, 6, 20, 0]
  - [5, 8.002244892333254, 0.8470823016708064, 1.7731305953428027, 0, 563, 5, 6, 20, 0]
  - [6, 9.686608626075532, 0.8870870274762518, 2.145336727112599, 0, 682, 6, 6, 20, 0]
  - [7, 9.686608626075532, 1.147520744814046, 2.3306533794575266, 0, 719, 4, 6, 20, 0]
  - [8, 9.972904576642739, 1.104014102431245, 2.1160970075711383, 0, 897, 4, 6, 20, 0]
  - [9, 9.972904576642739, 1.019394503587363, 2.2066463334343496, 0, 959, 7, 6, 20, 0]
  - [10, 10, 1.6207754573702453, 2.5571447576035293, 0, 1031, 5, 6, 20.01, 0.01]
  - [11, 10, 1.0820222908216586, 2.330905476512444, 0, 1140, 8, 6, 19.98, 0]
  - [12, 10, 1.0821809260475987, 2.010392175271968, 0, 1215, 10, 6, 20, 0]
  - [13, 10, 1.124839355212637, 2.1574996653652616, 0, 1314, 8, 6, 20, 0]
  - [14, 10, 1.6457869447562141, 2.579760759353997, 0, 1410, 7, 6, 20, 0]
  - [15, 10, 1.5459035051586898, 2.403107112156941, 0, 1533, 8, 6, 20, 0]
  - [16, 10, 1.6634290719233338, 2.5090515846757415, 0, 1600, 8, 6, 20, 0]
  - [17, 10, 1.8305489758840856, 2.601620965928473, 0, 1700, 9, 6, 20, 0]
  - [18, 10, 2.1299010852554296, 2.8967274340795814, 0, 1800, 8, 6, 20, 0]
  - [19, 10, 1.690117601586254, 2.8776964897791615, 0, 1900, 8, 6, 20, 0]
  - [20, 10, 1.9205768255744935, 2.764821148631001, 0, 2000, 10, 6, 20, 0]
  - [21, 10, 1.8277799979348635, 2.7266582867794655, 0, 2100, 12, 6, 20, 0]
  - [22, 10, 2.1267720108623944, 2.983914199091844, 0, 2200, 12, 6, 20, 0]
  - [23, 10, 1.4993270431861663, 2.5330856943715445, 0, 2320, 10, 6, 20, 0]
  - [24, 10, 1.9070301326986918, 2.943950404082773, 0, 2418, 11, 6, 20, 0]
  - [25, 10, 1.7503995435528439, 2.8236002369093236, 0, 2505, 13, 6, 20, 0]
  - [26, 10, 1.9779196206752503, 2.8962906471153613, 0, 2600, 12, 6, 20, 0]
  - [27, 10, 1.6423986867923535, 2.8336725111110064, 0, 2700, 12, 6, 20, 0]
  - [28, 10, 2.1098642645441985, 2.955149201858398, 0, 2800, 13, 6, 20, 0]
  - [29, 10, 2.2098418572907845, 3.104243788868457, 0, 2900, 14, 6, 20, 0]
  - [30, 10, 2.1907467529069122, 3.0099187780659458, 0, 3000, 10, 6, 20, 0]
  - [31, 10, 2.5276573067571304, 3.223731605029297, 0, 3100, 9, 6, 20, 0]
  - [32, 10, 1.984363152544897, 3.018360225896147, 0, 3200, 10, 6, 20, 0]
  - [33, 10, 2.036114665948369, 2.9379366871633463, 0, 3300, 11, 6, 20, 0]
  - [34, 10, 2.158875318256398, 2.988384914958668, 0, 3400, 12, 6, 20, 0]
  - [35, 10, 2.0804764012311194, 2.9764195565314764, 0, 3500, 11, 6, 20, 0]
  - [36, 10, 2.1863437316331495, 2.9439246868113695, 0, 3609, 14, 6, 20, 0]
  - [37, 10, 2.4027505777129385, 3.0089385365291457, 0, 3700, 13, 6, 20, 0]
  - [38, 10, 1.9780739023183673, 2.9828263520829963, 0, 3800, 11, 6, 20, 0]
  - [39, 10, 2.2670828083894805, 3.098357870372384, 0, 3900, 10, 6, 20, 0]
  - [40, 10, 1.9864592497667266, 2.7508092725367397, 0, 4000, 11, 6, 20, 0]
  - [41, 10, 2.242491121254086, 2.9194633224412314, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 2.474581683684103, 3.216171627886814, 0, 4200, 8, 6, 20, 0]
  - [43, 10, 1.9942983851780685, 3.067267185066679, 0, 4300, 8, 6, 20, 0]
  - [44, 10, 2.140537434293375, 2.9454103205160607, 0, 4400, 7, 6, 20, 0]
  - [45, 10, 2.024691299514507, 2.9094987494326943, 0, 4500, 7, 6, 20, 0]
  - [46, 10, 1.870549560308083, 2.7697655890134905, 0, 4600, 7, 6, 20, 0]
  - [47, 10, 2.122681533752773, 2.9824364908433973, 0, 4700, 8, 6, 20, 0]
  - [48, 10, 1.879956395304483, 2.7439986424028424, 0, 4800, 9, 6, 20, 0]
  - [49, 10, 2.360960663831106, 2.9980193294137196, 0, 4900, 8, 6, 20, 0]
  - [50, 10, 2.4460662048324098, 3.407728111482979, 0, 5000, 10, 6, 20, 0]
  - [51, 10, 2.2282277127364996, 3.330728359456832, 0, 5100, 12, 6, 20, 0]
  - [52, 10, 2.604421093075965, 3.338407937609987, 0, 5200, 13, 6, 20, 0]
  - [53, 10, 2.339333756447788, 3.144108922677886, 0, 5300, 10, 6, 20, 0]
  - [54, 10, 1.7987653928989595, 2.7145925046280808, 0, 5400, 9, 6, 20, 0]
  - [55, 10, 2.1522928973747493, 2.941819056131225, 0, 5500, 8, 6, 20, 0]
  - [56, 10, 1.8478767126307012, 2.8254751973256953, 0, 5600, 9, 6, 20, 0]
  - [57, 10, 2.0795540237148584, 2.6935572822172604, 0, 5700, 11, 6, 20, 0]
  - [58, 10, 2.0727789336374407, 2.8582976337530406, 0, 5800, 11, 6, 20, 0]
  - [59, 10, 2.008838555780467, 2.741321801701394, 0, 5900, 11, 6, 20, 0]
  - [60, 10, 2.2169415821864487, 3.052940892117741, 0, 6000, 11, 6, 20, 0]
  - [61, 10, 1.9941539760137301, 2.804005191886367, 0, 6100, 10, 6, 20, 0]
  - [62, 10, 1.6732027379636656, 2.7371216489903953, 0, 6200, 11, 6, 20, 0]
  - [63, 10, 2.249884433833861, 2.826373154881458, 0, 6300, 11, 6, 20, 0]
  - [64, 10, 2.4175960678872848, 2.640936334567504, 0, 6400, 9, 6, 20, 0]
  - [65, 10, 2.318414683520326, 2.7348263991543504, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 1.9161384817752554, 2.5733564663125685, 0, 6600, 7, 6, 20, 0]
  - [67, 10, 1.7486195820151422, 2.487299680722374, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 1.8999594749582465, 2.6564599454117728, 0, 6800, 7, 6, 20, 0]
  - [69, 10, 2.0257608526795097, 2.7123225925751204, 0, 6900, 4, 6, 20, 0]
  - [70, 10, 2.101119103476792, 2.790394579679534, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 1.895049058847176, 2.584561258223455, 0, 7100, 8, 6, 20, 0]
  - [72, 10, 2.355513977180042, 2.8320755096221952, 0, 7200, 11, 6, 20, 0]
  - [73, 10, 2.1391585552254364, 2.921750596644705, 0, 7300, 11, 6, 20, 0]
  - [74, 10, 2.8512543525426457, 2.963400597508025, 0, 7400, 9, 6, 20, 0]
  - [75, 10, 2.3717909722138195, 3.3323590011170414, 0, 7500, 7, 6, 20.01, 0.01]
  - [76, 10, 2.189444237413652, 3.2341646985855332, 0, 7600, 8, 6, 20, 0]
  - [77, 10, 2.3806758068597818, 3.1678599314502827, 0, 7700, 10, 6, 20, 0]
  - [78, 10, 2.3534162712700435, 3.078106682517537, 0, 7800, 10, 6, 20, 0]
  - [79, 10, 3.0030283297099265, 3.403575229815245, 0, 7900, 13, 6, 20, 0]
  - [80, 10, 2.5423264533432293, 3.146467722638022, 0, 8000, 11, 6, 20, 0]
  - [81, 10, 1.730352068677667, 2.7337864753997247, 0, 8100, 10, 6, 20, 0]
  - [82, 10, 1.8372803869476664, 2.850018106446644, 0, 8200, 12, 6, 20, 0]
  - [83, 10, 2.222817592854615, 3.1359859095124185, 0, 8300, 13, 6, 20, 0]
  - [84, 10, 2.093657192881528, 2.983149970626142, 0, 8409, 10, 6, 20, 0]
  - [85, 10, 2.6367697114780064, 3.210250409261216, 0, 8500, 9, 6, 20.01, 0.01]
  - [86, 10, 2.4524569335679067, 3.240772173859256, 0, 8600, 8, 6, 20, 0]
  - [87, 10, 2.4219919452476946, 3.2050632653400744, 0, 8700, 8, 6, 20, 0]
  - [88, 10, 2.790351330009019, 3.3443942376454876, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 2.4333673981907435, 3.2665758670828824, 0, 8900, 8, 6, 20, 0]
  - [90, 10, 1.9194150452497394, 3.0455956625614604, 0, 9000, 12, 6, 20, 0]
  - [91, 10, 2.364194593633075, 3.1981097173481747, 0, 9100, 9, 6, 20, 0]
  - [92, 10, 2.0773596248683193, 3.2046676786410275, 0, 9200, 9, 6, 20, 0]
  - [93, 10, 2.5569091291443033, 3.3308245312265043, 0, 9300, 8, 6, 20, 0]
  - [94, 10, 2.2978019075411353, 3.141614526767644, 0, 9400, 6, 6, 20.01, 0.01]
  - [95, 10, 2.1889072932996094, 2.8861465803890645, 0, 9500, 5, 6, 20.01, 0.01]
  - [96, 10, 1.6768394710703234, 2.703493197185545, 0, 9600, 6, 6, 20, 0]
  - [97, 10, 1.8284040762873297, 2.85084107789424, 0, 9700, 7, 6, 20, 0]
  - [98, 10, 2.269050012396937, 3.034122625103615, 0, 9800, 11, 6, 20, 0]
  - [99, 10, 1.78548814972399, 2.648427846231614, 0, 9900, 11, 6, 20, 0]
# checksum fnv1a64 3d084f1d3c2bce09
